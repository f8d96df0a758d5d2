"""The host's end of a line, on pyserial's ``serial_for_url``.

Any URL pyserial opens works: ``/dev/ttyUSB0``, ``/dev/pts/N`` (a pseudo-terminal),
``socket://HOST:PORT``, ``rfc2217://HOST:PORT``, ``loop://``. Every failure of the line
(it cannot be opened, it was unplugged, the peer closed it) is one `LinkDown`, so the
caller handles them all one way.
"""

from __future__ import annotations

import contextlib

import serial

__all__ = ["Link", "LinkDown", "BAUDRATE"]

BAUDRATE = 115200
"""bit/s on a real UART. The Uno's 16 MHz clock makes 115200 baud with U2X = 1, UBRR = 16 at
+2.1 % error (ATmega328P datasheet, "Examples of Baud Rate Setting"), within 8N1's
tolerance; the Arduino core picks exactly that setting."""


class LinkDown(Exception):
    """The line is not usable just now (the message says why)."""


class Link:
    """One serial line; `open` may be called again after a `LinkDown`."""

    def __init__(self, url: str, *, baudrate: int = BAUDRATE):
        self.url = url
        self.baudrate = baudrate
        self._port: serial.SerialBase | None = None

    @property
    def is_open(self) -> bool:
        return self._port is not None

    def open(self) -> None:
        """Open the line, dropping whatever was waiting on it. Raises `LinkDown` or, for a
        URL pyserial does not know, `ValueError`."""
        self.close()
        try:
            port = serial.serial_for_url(self.url, baudrate=self.baudrate, timeout=0,
                                         write_timeout=1.0)
        except serial.SerialException as e:
            raise LinkDown(str(e)) from None
        except OSError as e:
            raise LinkDown(f"{e.strerror or e}") from None
        with contextlib.suppress(serial.SerialException, OSError, NotImplementedError):
            port.reset_input_buffer()
        self._port = port

    def close(self) -> None:
        if self._port is not None:
            with contextlib.suppress(Exception):
                self._port.close()
        self._port = None

    def read(self, timeout: float) -> bytes:
        """Bytes that arrive within ``timeout`` s (returns as soon as some do)."""
        port = self._require()
        try:
            port.timeout = max(0.0, timeout)
            first = port.read(1)
            if not first:
                return b""
            port.timeout = 0
            return first + port.read(65536)
        except (serial.SerialException, OSError) as e:
            self.close()
            raise LinkDown(f"read failed: {e}") from None

    def write(self, data: bytes) -> None:
        port = self._require()
        try:
            port.write(data)
        except (serial.SerialException, OSError) as e:
            self.close()
            raise LinkDown(f"write failed: {e}") from None

    def _require(self) -> serial.SerialBase:
        if self._port is None:
            raise LinkDown("the line is closed")
        return self._port
