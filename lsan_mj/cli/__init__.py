"""The ``lsan`` command line, a thin layer: parse the arguments, call the library, print.

One module per group of commands, each registering its subcommands with
``add_parsers(sub)`` and holding one function ``_cmd_<name>(args) -> int`` per subcommand:
`runs` (demo, run, rerun, plot), `surface` (analyze, model, check-kinematics),
`validation` (crosscheck, identify, friction-sweep, validate, capacity), `hw` (hw run,
hw emulate). `entry` assembles the parser and turns errors into exit statuses; `args`
holds the shared argument types, `report` what several commands print or write, `engines`
the checks before a run, running an engine, and off-screen GL.
"""

from lsan_mj.cli.entry import main

__all__ = ["main"]
