"""Running the app under uvicorn with the limits a long-lived robot needs.

uvicorn's HTTP/1.1 protocol (h11) is kept, with three guards added at the connection level:

* **slow headers**: a connection must deliver a complete request head within
  ``HEADER_TIMEOUT_S`` of opening (or of its previous response); otherwise it is closed, so idle
  or trickling connections cannot pile up (slow *bodies* are cut off by ``read_text``);
* **connection limit**: past ``MAX_CONNECTIONS`` open connections a new one gets a JSON 503 and is
  closed at once, well below the process's file-descriptor limit (which is raised to its hard
  maximum, up to 8192, so accepting never fails);
* **every error is the documented JSON**, including uvicorn's own answer to malformed HTTP.

Proxy headers (``X-Forwarded-For``) are trusted only from the address given to ``--trust-proxy``:
by default the client address is the socket's, so no header can dodge the rate limit.
"""

from __future__ import annotations

import asyncio
import contextlib
from typing import Any

import h11
import uvicorn
from uvicorn.protocols.http.h11_impl import H11Protocol

from lingua_bt.interfaces.web.security import Exposure, error_bytes

HEADER_TIMEOUT_S = 10.0
MAX_CONNECTIONS = 512
FD_WANTED = 8192


def _raw_response(status: int, reason: str, body: bytes) -> bytes:
    head = (
        f"HTTP/1.1 {status} {reason}\r\ncontent-type: application/json\r\n"
        f"content-length: {len(body)}\r\nconnection: close\r\n\r\n"
    )
    return head.encode("latin-1") + body


class GuardedH11Protocol(H11Protocol):
    """uvicorn's h11 protocol with a request-head deadline, a connection cap and JSON errors."""

    header_timeout = HEADER_TIMEOUT_S
    max_connections = MAX_CONNECTIONS

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self._head_deadline: asyncio.TimerHandle | None = None

    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        if len(self.connections) > self.max_connections:
            body = error_bytes(503, "Busy", "Too many open connections; try again shortly.")
            transport.write(_raw_response(503, "Service Unavailable", body))
            transport.close()
            return
        self._arm_head_deadline()

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm_head_deadline()
        super().connection_lost(exc)

    def on_response_complete(self) -> None:
        super().on_response_complete()
        if not self.transport.is_closing():
            self._arm_head_deadline()  # the next request on this connection gets its own

    def handle_events(self) -> None:
        super().handle_events()
        if self.conn.their_state is not h11.IDLE:  # a whole request head has arrived
            self._disarm_head_deadline()

    def send_400_response(self, msg: str) -> None:
        body = error_bytes(400, "BadRequest", f"{msg} (malformed HTTP)")
        with contextlib.suppress(Exception):
            self.transport.write(_raw_response(400, "Bad Request", body))
        self.transport.close()

    def _arm_head_deadline(self) -> None:
        self._disarm_head_deadline()
        self._head_deadline = self.loop.call_later(self.header_timeout, self._head_too_slow)

    def _disarm_head_deadline(self) -> None:
        if self._head_deadline is not None:
            self._head_deadline.cancel()
            self._head_deadline = None

    def _head_too_slow(self) -> None:
        self._head_deadline = None
        if self.conn.their_state is h11.IDLE and not self.transport.is_closing():
            self.transport.close()


def raise_fd_limit(wanted: int = FD_WANTED) -> int:
    """Raise this process's open-file limit towards ``wanted`` (never above the hard limit)."""
    try:
        import resource
    except ImportError:  # pragma: no cover - not POSIX
        return -1
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    target = wanted if hard == resource.RLIM_INFINITY else min(wanted, hard)
    if soft != resource.RLIM_INFINITY and soft < target:
        with contextlib.suppress(ValueError, OSError):
            resource.setrlimit(resource.RLIMIT_NOFILE, (target, hard))
            return target
    return soft


def config(app: Any, exposure: Exposure, port: int, log_level: str = "warning") -> uvicorn.Config:
    """The uvicorn configuration of ``lingua serve`` (also used by the tests' live servers)."""
    return uvicorn.Config(
        app,
        host=exposure.host,
        port=port,
        http=GuardedH11Protocol,  # type: ignore[arg-type]
        ws="none",
        lifespan="on",
        log_level=log_level,
        proxy_headers=exposure.trusted_proxy is not None,
        forwarded_allow_ips=exposure.trusted_proxy or "127.0.0.1",  # ignored unless trusted
        timeout_keep_alive=5,
        timeout_graceful_shutdown=3,
        server_header=False,
    )
