"""The launcher's sub-commands."""
