"""The device's end of a line: a local TCP socket or a pseudo-terminal.

The host reaches either through pyserial (``socket://127.0.0.1:PORT``, or the pty's
``/dev/pts/N`` as a serial port). Both endpoints are non-blocking and survive the host
closing and reopening its side: a socket accepts the next connection, a pty keeps its
slave open so the line stays up between sessions.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import select
import socket
import tty

from lsan_mj.errors import UserError

__all__ = ["SocketEndpoint", "PtyEndpoint", "parse_listen"]


def parse_listen(url: str) -> tuple[str, int]:
    """``socket://HOST:PORT`` to ``(host, port)``; `UserError` otherwise."""
    m = re.fullmatch(r"socket://([^:/]+):(\d+)", url)
    if not m or int(m[2]) > 65535:
        raise UserError(f"--listen {url!r}: must be socket://HOST:PORT with PORT in "
                        "0..65535 (0: any free port), e.g. socket://127.0.0.1:5555")
    return m[1], int(m[2])


class SocketEndpoint:
    """A TCP server for one host at a time."""

    def __init__(self, host: str, port: int):
        self._srv = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._srv.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self._srv.bind((host, port))
        except OSError as e:
            self._srv.close()
            raise UserError(f"--listen socket://{host}:{port}: cannot listen there "
                            f"({e.strerror})") from None
        self._srv.listen(1)
        self._srv.setblocking(False)
        self._conn: socket.socket | None = None
        self.connections = 0

    @property
    def address(self) -> str:
        host, port = self._srv.getsockname()[:2]
        return f"socket://{host}:{port}"

    def wait(self, timeout: float) -> None:
        """Block until there may be something to read, at most ``timeout`` s."""
        fd = self._conn if self._conn is not None else self._srv
        select.select([fd], [], [], max(0.0, timeout))

    def read(self) -> bytes:
        if self._conn is None:
            try:
                self._conn, _ = self._srv.accept()
            except BlockingIOError:
                return b""
            self._conn.setblocking(False)
            self._conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            self.connections += 1
        try:
            data = self._conn.recv(65536)
        except BlockingIOError:
            return b""
        except OSError:
            data = b""
        if not data:
            self._drop()
        return data

    def write(self, data: bytes) -> None:
        if self._conn is None or not data:
            return
        try:
            self._conn.sendall(data)
        except OSError:
            self._drop()

    @property
    def connected(self) -> bool:
        return self._conn is not None

    def _drop(self) -> None:
        if self._conn is not None:
            with contextlib.suppress(OSError):
                self._conn.close()
        self._conn = None

    def close(self) -> None:
        self._drop()
        self._srv.close()


class PtyEndpoint:
    """A pseudo-terminal pair in raw mode; the host opens `path` as a serial port."""

    def __init__(self):
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)  # no echo, no line editing: a binary line
        os.set_blocking(self._master, False)
        self.path = os.ttyname(self._slave)
        self.connections = 0
        self.connected = True

    @property
    def address(self) -> str:
        return self.path

    def wait(self, timeout: float) -> None:
        select.select([self._master], [], [], max(0.0, timeout))

    def read(self) -> bytes:
        try:
            return os.read(self._master, 65536)
        except BlockingIOError:
            return b""
        except OSError as e:
            if e.errno == errno.EIO:  # no one on the slave side just now
                return b""
            raise

    def write(self, data: bytes) -> None:
        try:
            os.write(self._master, data)
        except (BlockingIOError, OSError):
            # The host is not reading (closed, or gone): the line drops what it cannot
            # carry, as a real UART does.
            return

    def close(self) -> None:
        for fd in (self._master, self._slave):
            with contextlib.suppress(OSError):
                os.close(fd)
