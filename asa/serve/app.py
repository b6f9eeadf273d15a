"""The ASGI application of ``asa serve`` (Starlette): routes, token check, limits, JSON errors.

========  ===========  ===========================================================
method    path         what
========  ===========  ===========================================================
GET       /            the live preview page: type a line, hear it, watch the head
GET       /health      ``{"status": "ok", ...}`` with the workers and the queue
GET       /voices      the voices of the speech backend
GET       /formats     the script formats ``POST /speak`` can answer in
POST      /speak       JSON ``{"text": ..., "format": "json", "seed": 0, ...}`` -> the script
WS        /stream      sentence-by-sentence speech and motion (:mod:`asa.serve.stream`)
========  ===========  ===========================================================

Every error is JSON ``{"error": message, "status": code}`` with a 4xx status (503 with
``Retry-After`` when the queue is full), and the server goes on serving.
"""

from __future__ import annotations

import asyncio
import gc
import hmac
import json
import logging
import socket
from contextlib import asynccontextmanager
from urllib.parse import parse_qs, urlsplit

from starlette.applications import Starlette
from starlette.exceptions import HTTPException
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Route, WebSocketRoute
from starlette.websockets import WebSocket

import asa
from asa.errors import AsaError, ParameterError
from asa.serve.config import ServerConfig
from asa.serve.options import SPEAK_FIELDS, speak_options
from asa.serve.stream import stream_session
from asa.serve.workers import Busy, WorkerDied, WorkerPool, document_job, voices_job
from asa.settings import Settings
from huge.errors import HugeError

__all__ = ["MAX_HEADER_BYTES", "create_app", "run_server", "uvicorn_options"]

_LOG = logging.getLogger("asa.serve")
#: Largest request headers, bytes (names, values and their separators).
MAX_HEADER_BYTES = 16 * 1024
_SPEAK_REQUEST = {"text", "format", "seed", "dialect", *SPEAK_FIELDS}
_MEDIA_TYPES = {
    "json": "application/json",
    "huge": "application/xml",
    "bml": "application/xml",
    "wav": "audio/wav",
    "gltf": "model/gltf+json",
    "glb": "model/gltf-binary",
    "ssml": "application/ssml+xml",
}


class _Refused(Exception):
    def __init__(self, status: int, message: str, headers: dict[str, str] | None = None) -> None:
        super().__init__(message)
        self.status = status
        self.headers = headers or {}


def _error(status: int, message: str, headers: dict[str, str] | None = None) -> JSONResponse:
    return JSONResponse({"error": message, "status": status}, status_code=status, headers=headers)


class _Guard:
    """ASGI middleware: the token on every request and WebSocket connect; no foreign pages;
    at most ``limit`` requests and streams at once.

    A web page of another site, open in the user's browser, could otherwise reach a server
    on 127.0.0.1 (browsers let any page open a WebSocket or send a POST anywhere): a request
    whose ``Origin`` header names another site than the one it is sent to is refused.
    Programs that send no ``Origin`` (curl, Python clients) are not affected.

    A refused WebSocket handshake is answered over HTTP with the same JSON error as any
    request (the ASGI WebSocket denial response), where the server supports it.
    """

    def __init__(self, app, token: str | None, limit: int) -> None:
        self.app = app
        self.token = token.encode("utf-8") if token else None
        self.limit = limit
        self.active = 0

    @staticmethod
    def _header(scope, wanted: bytes) -> bytes | None:
        for name, value in scope.get("headers", ()):
            if name == wanted:
                return value
        return None

    def _given(self, scope) -> bytes:
        value = self._header(scope, b"authorization")
        if value is not None and value[:7].lower() == b"bearer ":
            return value[7:].strip()
        # Browsers cannot set headers on a WebSocket: the page passes ?token=.
        query = parse_qs(scope.get("query_string", b"").decode("latin-1"))
        return query.get("token", [""])[-1].encode("utf-8")

    def _foreign(self, scope) -> bool:
        origin = self._header(scope, b"origin")
        if origin is None:
            return False
        host = self._header(scope, b"host") or b""
        return urlsplit(origin.decode("latin-1")).netloc.encode("latin-1").lower() != host.lower()

    async def _refuse(self, scope, receive, send, status: int, message: str, headers=None):
        await _refuse(scope, receive, send, status, message, headers)

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
        elif sum(len(k) + len(v) + 4 for k, v in scope.get("headers", ())) > MAX_HEADER_BYTES:
            # h11 bounds only headers still arriving; ones that came whole are counted here.
            await self._refuse(
                scope,
                receive,
                send,
                431,
                f"request headers larger than {MAX_HEADER_BYTES // 1024} KiB; "
                "send fewer or shorter headers",
            )
        elif self.active >= self.limit:
            await self._refuse(
                scope,
                receive,
                send,
                503,
                f"the server has {self.active} requests and streams open, its limit; retry soon",
                {"Retry-After": "1"},
            )
        elif self._foreign(scope):
            await self._refuse(
                scope, receive, send, 403, "requests from pages of other sites are refused"
            )
        elif self.token is not None and not hmac.compare_digest(self._given(scope), self.token):
            await self._refuse(
                scope,
                receive,
                send,
                401,
                "missing or wrong token: send 'Authorization: Bearer TOKEN' (or ?token=TOKEN)",
                {"WWW-Authenticate": "Bearer"},
            )
        else:
            self.active += 1
            try:
                await self.app(scope, receive, send)
            finally:
                self.active -= 1


async def _refuse(scope, receive, send, status: int, message: str, headers=None) -> None:
    """Answer ``scope`` with the JSON error; a WebSocket handshake is refused the same way
    over HTTP where the server can (else closed with 1008, the reason cut to 100 bytes)."""
    if scope["type"] == "websocket":
        await receive()  # the connect event
        if "websocket.http.response" not in scope.get("extensions", {}):
            await send({"type": "websocket.close", "code": 1008, "reason": message[:100]})
            return
    await _error(status, message, headers)(scope, receive, send)


async def _body(request: Request, config: ServerConfig) -> bytes:
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > config.max_body:
        raise _Refused(413, f"request body larger than {config.max_body} bytes")
    chunks, size = [], 0

    async def read() -> None:
        nonlocal size
        async for chunk in request.stream():
            size += len(chunk)
            if size > config.max_body:
                raise _Refused(413, f"request body larger than {config.max_body} bytes")
            chunks.append(chunk)

    try:
        await asyncio.wait_for(read(), config.body_timeout)
    except TimeoutError:
        raise _Refused(408, f"request body not received within {config.body_timeout:g} s") from None
    return b"".join(chunks)


def _speak_request(
    data: bytes, config: ServerConfig, base: Settings
) -> tuple[str, Settings, str, dict]:
    from asa.formats import FORMATS

    try:
        request = json.loads(data)
    except (ValueError, RecursionError) as error:
        raise _Refused(400, f'the body is not valid JSON ({error}); send {{"text": ...}}') from None
    if not isinstance(request, dict):
        raise _Refused(400, 'the body must be a JSON object such as {"text": "Hello."}')
    unknown = sorted(set(request) - _SPEAK_REQUEST)
    if unknown:
        raise _Refused(
            422,
            f"unknown field(s) {', '.join(unknown)}; allowed: {', '.join(sorted(_SPEAK_REQUEST))}",
        )
    text = request.get("text")
    if not isinstance(text, str) or not text.strip():
        raise _Refused(422, "'text' must be a non-empty string")
    if len(text) > config.max_text:
        raise _Refused(
            413, f"text of {len(text)} characters is longer than the limit of {config.max_text}"
        )
    format_name = request.get("format", "json")
    if format_name not in FORMATS:
        raise _Refused(
            422,
            f"unknown format {format_name!r}; known formats: {', '.join(FORMATS)} (GET /formats)",
        )
    seed = request.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise _Refused(422, f"seed must be an integer from 0 to 2**63-1, got {seed!r}")
    format_options = {}
    if request.get("dialect") is not None:
        if format_name != "bml":
            raise _Refused(422, "'dialect' applies to format bml only")
        from asa.formats.bml import DIALECTS

        if request["dialect"] not in DIALECTS:
            raise _Refused(
                422, f"dialect must be one of {', '.join(DIALECTS)}, got {request['dialect']!r}"
            )
        format_options["dialect"] = request["dialect"]
    try:
        settings = speak_options(request, base=base).replace(seed=seed)
    except (AsaError, HugeError) as error:
        raise _Refused(422, str(error)) from None
    return text, settings, format_name, format_options


def _busy(error: Busy | WorkerDied) -> _Refused:
    retry = error.retry_after if isinstance(error, Busy) else 1
    return _Refused(503, str(error), {"Retry-After": str(retry)})


def create_app(config: ServerConfig | None = None, *, pool: WorkerPool | None = None) -> Starlette:
    """The ASGI application serving ``config``.

    Parameters
    ----------
    config : ServerConfig, optional
        Settings (defaults: 127.0.0.1, two workers, no token).
    pool : WorkerPool, optional
        Workers to use; by default the application starts its own when it starts (ASGI
        lifespan) and stops them when it stops.

    Returns
    -------
    starlette.applications.Starlette
        ``app.state.pool`` is the worker pool once started.
    """
    config = config or ServerConfig()
    base = config.settings()
    owned = pool is None
    voices: dict[str, list[str]] = {}

    @asynccontextmanager
    async def lifespan(app):
        nonlocal pool
        if pool is None:
            pool = WorkerPool(
                workers=config.workers,
                max_queue=config.max_queue,
                model=config.model,
                backend=config.backend,
            )
            await asyncio.to_thread(pool.start)
            # This loop reads the results itself: no hand-off from a reader thread.
            pool.serve_on(asyncio.get_running_loop())
        app.state.pool = pool
        from asa.serve.stream import sentence_chunks

        sentence_chunks("Ready. Go.")  # the sentence splitter (the workers tag, not this)
        if owned:
            # What is loaded now lives as long as the server: out of the collector's way,
            # whose full collections would otherwise walk it (20 ms seen mid-request).
            gc.collect()
            gc.freeze()
        try:
            yield
        finally:
            if owned:
                await asyncio.to_thread(pool.close)
                pool = None  # a next start (lifespan) starts new workers

    async def health(request: Request) -> Response:
        return JSONResponse(
            {
                "status": "ok",
                "version": asa.__version__,
                "workers": pool.workers,
                "queue": {"pending": pool.pending, "limit": pool.max_queue},
                "jobs_completed": pool.completed,
                "pace": config.pace,
                "livelink": str(config.livelink) if config.livelink else None,
            }
        )

    async def list_voices(request: Request) -> Response:
        backend = config.backend
        if backend not in voices:
            try:
                voices[backend] = await pool.run(voices_job, backend)
            except (Busy, WorkerDied) as error:
                raise _busy(error) from None
            except (AsaError, HugeError) as error:
                return _error(422, str(error))
        return JSONResponse({"backend": backend, "voices": voices[backend]})

    async def formats(request: Request) -> Response:
        from asa.formats import FORMATS

        return JSONResponse(
            {
                "formats": [
                    {
                        "name": f.name,
                        "extensions": list(f.extensions),
                        "description": f.description,
                        "media_type": _media_type(f.name, f.binary),
                    }
                    for f in FORMATS.values()
                ]
            }
        )

    async def speak(request: Request) -> Response:
        text, settings, format_name, format_options = _speak_request(
            await _body(request, config), config, base
        )
        try:
            data = await pool.run(document_job, text, settings, format_name, format_options)
        except (Busy, WorkerDied) as error:
            raise _busy(error) from None
        except (AsaError, HugeError) as error:
            raise _Refused(422, str(error)) from None
        from asa.formats import FORMATS

        return Response(data, media_type=_media_type(format_name, FORMATS[format_name].binary))

    async def page(request: Request) -> Response:
        from asa.viz.preview import live_preview_html

        return HTMLResponse(live_preview_html())

    async def stream(websocket: WebSocket) -> None:
        await stream_session(websocket, config=config, pool=pool, base=base)

    async def no_stream(websocket: WebSocket) -> None:
        await _refuse(
            websocket.scope,
            websocket.receive,
            websocket.send,
            404,
            f"no WebSocket at {websocket.url.path}; the stream is at /stream",
        )

    async def refused(request: Request, error: _Refused) -> Response:
        return _error(error.status, str(error), error.headers)

    async def http_error(request: Request, error: HTTPException) -> Response:
        return _error(error.status_code, str(error.detail), error.headers)

    async def server_error(request: Request, error: Exception) -> Response:
        _LOG.exception("internal error on %s %s", request.method, request.url.path)
        return _error(500, "internal error of the server (see its log)")

    app = Starlette(
        routes=[
            Route("/", page, methods=["GET"]),
            Route("/health", health, methods=["GET"]),
            Route("/voices", list_voices, methods=["GET"]),
            Route("/formats", formats, methods=["GET"]),
            Route("/speak", speak, methods=["POST"]),
            WebSocketRoute("/stream", stream),
            WebSocketRoute("/{path:path}", no_stream),
        ],
        exception_handlers={_Refused: refused, HTTPException: http_error, Exception: server_error},
        lifespan=lifespan,
    )
    app.add_middleware(_Guard, token=config.token, limit=max(64, 4 * config.max_queue))
    app.state.config = config
    return app


def _media_type(name: str, binary: bool) -> str:
    if name in _MEDIA_TYPES:
        return _MEDIA_TYPES[name]
    return "application/octet-stream" if binary else "text/plain; charset=utf-8"


def uvicorn_options(config: ServerConfig) -> dict:
    """The uvicorn settings that enforce ``config``'s limits (message size, headers, idle).

    The protocols are uvicorn's h11 and websockets ones with JSON errors and a deadline for
    request headers (:mod:`asa.serve.protocols`); the number of requests and streams open
    at once is bounded by the application, which answers a JSON 503 beyond it.
    """
    from asa.serve.protocols import protocol_classes

    header_bytes = MAX_HEADER_BYTES
    http_protocol, ws_protocol = protocol_classes(
        header_timeout=config.body_timeout, max_header_bytes=header_bytes
    )
    return {
        "http": http_protocol,
        "ws": ws_protocol,
        "ws_max_size": config.max_message,
        # PCM hardly compresses, and deflating it would cost more than sending it.
        "ws_per_message_deflate": False,
        # Header size and time, and idle keep-alive are bounded too.
        "h11_max_incomplete_event_size": header_bytes,
        "timeout_keep_alive": 5,
        "server_header": False,
    }


def _listen(host: str, port: int) -> socket.socket:
    """A listening socket on ``host:port``, or a ParameterError saying why there is none."""
    try:
        family = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0][0]
        sock = socket.socket(family, socket.SOCK_STREAM)
    except (OSError, UnicodeError) as error:
        raise ParameterError(f"cannot listen on --host {host!r}: {error}") from None
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((host, port))
        sock.listen(2048)
    except OSError as error:
        sock.close()
        raise ParameterError(
            f"cannot listen on {host}:{port}: {error.strerror or error}; "
            "choose another --port (0 picks a free one) or stop what uses it"
        ) from None
    return sock


def run_server(config: ServerConfig, *, log_level: str = "info") -> None:
    """Serve ``config`` with uvicorn until interrupted (blocks).

    Parameters
    ----------
    config : ServerConfig
    log_level : str
        uvicorn's log level (``info`` prints one line per request).

    Raises
    ------
    ParameterError
        The address cannot be listened on (in use, not this machine's); nothing started.
    """
    import uvicorn

    sock = _listen(config.host, config.port)
    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    print(f"asa serve: listening on http://{shown}:{port}/ ({config.workers} workers)", flush=True)
    server = uvicorn.Server(
        uvicorn.Config(create_app(config), log_level=log_level, **uvicorn_options(config))
    )
    try:
        server.run(sockets=[sock])
    except KeyboardInterrupt:
        pass  # uvicorn has shut down cleanly and passes Ctrl+C on: the way to stop a server
    finally:
        sock.close()
