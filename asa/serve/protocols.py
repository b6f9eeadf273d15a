"""uvicorn's HTTP and WebSocket protocols with JSON errors and a deadline for request headers.

Some bad requests never reach the application: a request line or headers that are not HTTP,
headers larger than the limit, a WebSocket handshake that is not one. uvicorn answers those
itself, in plain text; these subclasses answer them as the application answers everything,
``{"error": message, "status": code}`` with a 4xx status. The HTTP protocol also gives a
client ``header_timeout`` seconds to send a whole request line and headers (uvicorn waits
for them without end once a connection is open): a client that trickles them is answered
408 and disconnected.

The classes are made per server by :func:`protocol_classes` and given to uvicorn as its
``http`` and ``ws`` settings (:func:`asa.serve.app.uvicorn_options`).
"""

from __future__ import annotations

import dataclasses
import http
import json
import socket

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol
from uvicorn.protocols.websockets.websockets_sansio_impl import WebSocketsSansIOProtocol

__all__ = ["error_body", "protocol_classes"]


def error_body(status: int, message: str) -> bytes:
    """The JSON error body every refusal of the server carries."""
    return json.dumps({"error": message, "status": status}, ensure_ascii=False).encode("utf-8")


def _response(status: int, message: str) -> bytes:
    body = error_body(status, message)
    head = (
        f"HTTP/1.1 {status} {http.HTTPStatus(status).phrase}\r\n"
        "content-type: application/json\r\n"
        f"content-length: {len(body)}\r\n"
        "connection: close\r\n\r\n"
    )
    return head.encode("ascii") + body


class _JsonH11Protocol(H11Protocol):
    header_timeout = 10.0
    max_header_bytes = 16 * 1024

    def connection_made(self, transport) -> None:
        super().connection_made(transport)
        self._header_timer = None
        self._arm_header_timer()

    def _arm_header_timer(self) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
        self._header_timer = self.loop.call_later(self.header_timeout, self._headers_late)

    def _headers_late(self) -> None:
        self._header_timer = None
        if self.transport.is_closing() or self.transport.get_protocol() is not self:
            return  # closed, or a WebSocket now
        if self.conn.their_state is not h11.IDLE:
            return  # a request is being read or answered: the application's deadlines hold
        if self.conn.trailing_data[0]:  # part of a request came, the rest did not
            self.transport.write(
                _response(408, f"request headers not received within {self.header_timeout:g} s")
            )
        self.transport.close()

    def on_response_complete(self) -> None:
        super().on_response_complete()
        if not self.transport.is_closing():
            self._arm_header_timer()  # for the next request on this connection

    def connection_lost(self, exc) -> None:
        if self._header_timer is not None:
            self._header_timer.cancel()
            self._header_timer = None
        super().connection_lost(exc)

    def send_400_response(self, msg: str) -> None:
        # h11 refused what came: headers beyond the size limit, or not HTTP at all.
        if len(self.conn.trailing_data[0]) > self.max_header_bytes:
            status = 431
            message = (
                f"request line and headers larger than {self.max_header_bytes // 1024} KiB; "
                "send fewer or shorter headers"
            )
        else:
            status, message = 400, "malformed HTTP request (request line or headers)"
        self.transport.write(_response(status, message))
        self.transport.close()


#: Kernel send buffer of a WebSocket connection, bytes: a sentence's audio (about 300 KB
#: for 7 s) and its JSON go to the kernel in one write, instead of in pieces, each waiting
#: for the client to read the one before (the default buffer starts at 16 KB and grows
#: with the connection's traffic).
WEBSOCKET_SEND_BUFFER = 1 << 20


class _JsonWebSocketProtocol(WebSocketsSansIOProtocol):
    def connection_made(self, transport) -> None:
        super().connection_made(transport)
        sock = transport.get_extra_info("socket")
        if sock is not None:
            try:
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, WEBSOCKET_SEND_BUFFER)
            except OSError:
                pass  # the system's buffer, which grows by itself

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        # Every refusal of a handshake by the websockets library (not a WebSocket request,
        # a bad key or version, headers over its limits) is made by reject(): in text.
        text_reject = self.conn.reject

        def reject(status, text: str):
            response = text_reject(status, text)
            if response.headers.get("Content-Type", "").startswith("text/plain"):
                code = int(status)
                body = error_body(code, text.strip() or http.HTTPStatus(code).phrase)
                del response.headers["Content-Type"]
                del response.headers["Content-Length"]
                response.headers["Content-Type"] = "application/json"
                response.headers["Content-Length"] = str(len(body))
                response = dataclasses.replace(response, body=body)
            return response

        self.conn.reject = reject


def protocol_classes(*, header_timeout: float, max_header_bytes: int) -> tuple[type, type]:
    """The HTTP and WebSocket protocol classes of one server.

    Parameters
    ----------
    header_timeout : float
        Seconds a client has to send a request line and its headers.
    max_header_bytes : int
        The header size limit given to h11 (``h11_max_incomplete_event_size``), bytes.

    Returns
    -------
    (type, type)
        uvicorn's ``http`` and ``ws`` protocol classes.
    """
    attributes = {"header_timeout": header_timeout, "max_header_bytes": max_header_bytes}
    return type("AsaHttpProtocol", (_JsonH11Protocol,), attributes), _JsonWebSocketProtocol
