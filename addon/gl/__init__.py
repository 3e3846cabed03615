"""A model of the GL 1.x state that lighting touches, with GL's defaults and error rules."""
