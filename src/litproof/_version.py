"""The engine version, in one place (imported by the package and by the cache key)."""

__version__ = "0.1.0"
