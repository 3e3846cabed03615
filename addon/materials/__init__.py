"""GL material tables: one model of a named GL material, its normalised JSON, and the readers
of the forms old assets carry (bpy-free)."""
