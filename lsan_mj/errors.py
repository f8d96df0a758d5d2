"""Exceptions for user errors; the CLI prints them as one line and exits with status 2."""


class UserError(ValueError):
    """Bad input from the user (a command-line value, a file); the message says what to do."""
