"""Exceptions the CLI turns into one line and a non-zero exit (never a traceback)."""


class UserError(ValueError):
    """Bad input from the user (a command-line value, a file); the message says what to do.
    Exit status 2."""


class TwinDivergence(RuntimeError):
    """The MuJoCo twin diverged (non-finite state or a MuJoCo warning). Exit status 3.

    Attributes:
      time: simulated time of the divergence, seconds.
      trajectory: the `Trajectory` recorded up to the last control instant before it.
      summary: the result summary computed up to then (``diverged`` holds the message).
    """

    def __init__(self, message: str, *, time: float, trajectory=None, summary=None):
        super().__init__(message)
        self.time = time
        self.trajectory = trajectory
        self.summary = summary
