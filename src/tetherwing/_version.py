"""The package version (one place; pyproject.toml states the same, checked by a test)."""

__version__ = "0.1.0"
