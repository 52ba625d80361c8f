"""The errors a user may see: each carries a one-line message meant for them."""


class CreeptureError(Exception):
    """Base class of every error the CLI and the lab report as one line."""


class ConfigError(CreeptureError, ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


class GenomeError(CreeptureError, ValueError):
    """A genome file or array has the wrong format, shape or values."""


class RunError(CreeptureError):
    """A run directory cannot be created, read or continued."""
