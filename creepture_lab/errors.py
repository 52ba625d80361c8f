"""The errors a user may see: each carries a one-line message meant for them."""


class CreeptureError(Exception):
    """Base class of every error the CLI and the lab report as one line."""

    def __str__(self) -> str:
        # one line whatever the message quotes: a key or a value read from a file may hold
        # a line break, which is shown escaped
        return super().__str__().replace("\r", "\\r").replace("\n", "\\n")


class ConfigError(CreeptureError, ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


class GenomeError(CreeptureError, ValueError):
    """A genome file or array has the wrong format, shape or values."""


class RunError(CreeptureError):
    """A run directory cannot be created, read or continued."""


class RunLockedError(RunError):
    """A run directory is being written by another process (its lock is held)."""
