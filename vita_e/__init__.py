"""VITA-E: an interruptible, formally specified dual-model VLA runtime."""

__version__ = "0.1.0"
