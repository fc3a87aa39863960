"""Data side of dialnav: imports from the runtime, never imported by it."""
