"""User-facing errors: the CLI prints these on one line and exits 2 (no traceback)."""


class UserError(ValueError):
    """A mistake in what the user gave (file, option, design); the message says what and where."""
