"""Compiled model: generated C, the hand-written simulator, and the cffi build step."""
