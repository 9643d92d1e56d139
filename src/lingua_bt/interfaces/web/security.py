"""The viewer's boundaries: who may talk to it, how fast, and what a request may hold.

* ``Exposure``: where the server listens. Loopback (the default) checks the ``Host`` header (a
  DNS-rebinding guard). Anything beyond loopback needs ``--allow-remote``, prints a warning and
  requires an access token on every request: ``Authorization: Bearer <token>``, or the cookie the
  page gets when it is first opened with ``?token=<token>`` (``EventSource`` cannot send headers).
* ``Guard``: ASGI middleware enforcing both, answering with the documented JSON error.
* ``RateLimiter``: a token bucket per client address, at most ``max_clients`` buckets, the least
  recently used evicted first (a flood of new addresses never resets everyone's bucket).
* ``read_text``: a posted ``{"text": ...}`` read with a size cap and a time limit, as
  ``application/json`` (any letter case), its text cleaned like every other input.
"""

from __future__ import annotations

import hmac
import ipaddress
import json
import os
import secrets
import time
from collections import OrderedDict
from dataclasses import dataclass
from http.cookies import SimpleCookie
from typing import Any
from urllib.parse import parse_qs

import anyio
from starlette.requests import Request
from starlette.responses import JSONResponse

from lingua_bt.errors import UsageError
from lingua_bt.text import clean_text

MAX_BODY = 4096
MAX_TEXT = 1000
BODY_TIMEOUT_S = 5.0
LOOPBACK_HOSTS = ["127.0.0.1", "localhost", "[::1]", "::1"]
COOKIE = "lingua_token"
MIN_TOKEN = 16


class ApiError(Exception):
    """A request we refuse, with the status and the JSON error it gets."""

    def __init__(self, status: int, kind: str, message: str) -> None:
        super().__init__(message)
        self.status, self.kind, self.message = status, kind, message


def error_response(status: int, kind: str, message: str) -> JSONResponse:
    return JSONResponse({"error": {"kind": kind, "message": message}}, status_code=status)


def error_bytes(status: int, kind: str, message: str) -> bytes:
    return json.dumps({"error": {"kind": kind, "message": message}}).encode()


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False  # a host name other than localhost may resolve anywhere


@dataclass(frozen=True)
class Exposure:
    """Where the server listens and what it asks of requests."""

    host: str = "127.0.0.1"
    token: str | None = None
    trusted_proxy: str | None = None

    @classmethod
    def for_host(
        cls,
        host: str,
        allow_remote: bool = False,
        token: str | None = None,
        trusted_proxy: str | None = None,
    ) -> Exposure:
        """Check the options of ``lingua serve``: beyond loopback only when allowed, and then
        always with a token (given, ``$LINGUA_TOKEN``, or a fresh random one)."""
        remote = not is_loopback(host)
        if remote and not allow_remote:
            raise UsageError(
                f"lingua serve: --host {host} would let other machines control the robot; add "
                "--allow-remote to do so (every request then needs the access token)."
            )
        token = token or os.environ.get("LINGUA_TOKEN") or None
        if remote and token is None:
            token = secrets.token_urlsafe(24)
        if token is not None and len(token) < MIN_TOKEN:
            raise UsageError(f"lingua serve: the token must be at least {MIN_TOKEN} characters.")
        if trusted_proxy is not None:
            try:
                ipaddress.ip_address(trusted_proxy)
            except ValueError:
                raise UsageError(
                    f"lingua serve: --trust-proxy wants an IP address, not {trusted_proxy!r}."
                ) from None
        return cls(host, token, trusted_proxy)

    @property
    def remote(self) -> bool:
        return not is_loopback(self.host)

    def allowed_hosts(self) -> list[str] | None:
        """The Host check on loopback; none beyond it (the token guards instead)."""
        return None if self.remote else LOOPBACK_HOSTS

    def warnings(self) -> list[str]:
        if not self.remote:
            return []
        return [
            f"listening on {self.host}: anyone who can reach this machine and has the token "
            "can control the robot. The token is in the URL above; keep it secret.",
        ]


class Guard:
    """ASGI middleware: the Host check and the access token, refused as documented JSON."""

    def __init__(
        self, app: Any, allowed_hosts: list[str] | None = None, token: str | None = None
    ) -> None:
        self.app, self.allowed_hosts, self.token = app, allowed_hosts, token

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope["headers"]}
        if self.allowed_hosts is not None and _host(headers.get("host", "")) not in {
            _host(h) for h in self.allowed_hosts
        }:
            response = error_response(
                400, "BadHost", "This server answers only to 127.0.0.1 or localhost."
            )
            await response(scope, receive, send)
            return
        if self.token is not None:
            given, from_query = _presented(headers, scope.get("query_string", b""))
            if given is None or not hmac.compare_digest(given.encode(), self.token.encode()):
                response = error_response(
                    401, "Unauthorized", "This server needs its access token (?token=...)."
                )
                await response(scope, receive, send)
                return
            if from_query:  # the page was opened with ?token=: remember it for its requests
                await self.app(scope, receive, _with_cookie(send, self.token))
                return
        await self.app(scope, receive, send)


def _host(value: str) -> str:
    value = value.strip().lower()
    if value.startswith("["):
        return value.split("]")[0] + "]"
    return value.rsplit(":", 1)[0] if value.count(":") == 1 else value


def _presented(headers: dict[str, str], query: bytes) -> tuple[str | None, bool]:
    auth = headers.get("authorization", "")
    if auth.lower().startswith("bearer "):
        return auth[7:].strip(), False
    cookie = SimpleCookie()
    try:
        cookie.load(headers.get("cookie", ""))
    except Exception:  # a malformed Cookie header is simply no cookie
        cookie = SimpleCookie()
    if COOKIE in cookie:
        return cookie[COOKIE].value, False
    values = parse_qs(query.decode("latin-1")).get("token")
    return (values[0], True) if values else (None, False)


def _with_cookie(send: Any, token: str) -> Any:
    async def wrapped(message: Any) -> None:
        if message["type"] == "http.response.start":
            value = f"{COOKIE}={token}; Path=/; HttpOnly; SameSite=Strict".encode()
            message = {**message, "headers": [*message.get("headers", []), (b"set-cookie", value)]}
        await send(message)

    return wrapped


class RateLimiter:
    """A token bucket per client: ``burst`` posts at once, refilled at ``per_second``."""

    def __init__(self, per_second: float = 5.0, burst: int = 10, max_clients: int = 10_000) -> None:
        self.per_second, self.burst, self.max_clients = per_second, burst, max_clients
        self._buckets: OrderedDict[str, tuple[float, float]] = OrderedDict()

    def allow(self, client: str) -> bool:
        now = time.monotonic()
        tokens, last = self._buckets.pop(client, (float(self.burst), now))
        tokens = min(float(self.burst), tokens + (now - last) * self.per_second)
        allowed = tokens >= 1.0
        self._buckets[client] = (tokens - 1.0 if allowed else tokens, now)  # now the newest
        while len(self._buckets) > self.max_clients:  # bounded: the longest idle goes first
            self._buckets.popitem(last=False)
        return allowed

    def __len__(self) -> int:
        return len(self._buckets)


async def read_text(request: Request, max_body: int = MAX_BODY) -> str:
    """The cleaned ``text`` of a posted ``{"text": ...}``, read with a size cap and a time
    limit, or an ``ApiError``."""
    media = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if media != "application/json":
        raise ApiError(415, "UnsupportedMediaType", "Send the body as application/json.")
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > max_body:
        raise ApiError(413, "TooLarge", f"The body is over {max_body} bytes.")
    body = bytearray()
    try:
        with anyio.fail_after(BODY_TIMEOUT_S):  # a body sent a byte a minute is cut off
            async for chunk in request.stream():  # a lying or missing Content-Length is capped too
                body.extend(chunk)
                if len(body) > max_body:
                    raise ApiError(413, "TooLarge", f"The body is over {max_body} bytes.")
    except TimeoutError:
        raise ApiError(
            408, "RequestTimeout", f"The body took over {BODY_TIMEOUT_S:g} s to arrive."
        ) from None
    try:
        data = json.loads(body.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ApiError(400, "MalformedJSON", f"The body is not valid JSON ({err}).") from None
    except RecursionError:
        raise ApiError(400, "MalformedJSON", "The body is JSON nested too deeply.") from None
    if not isinstance(data, dict) or not isinstance(data.get("text"), str):
        raise ApiError(400, "BadRequest", 'Send a JSON object like {"text": "pick up the block"}.')
    text = clean_text(data["text"])  # whitespace folded; controls, escapes, surrogates gone
    if not text:
        raise ApiError(400, "BadRequest", "The text is empty.")
    if len(text) > MAX_TEXT:
        raise ApiError(413, "TooLarge", f"The text is over {MAX_TEXT} characters.")
    return text
