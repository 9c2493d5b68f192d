"""Starting a viser server safely: loopback by default, a clear error when the port is taken."""

from __future__ import annotations

import contextlib
import io
import socket
import time
from typing import TYPE_CHECKING

from multipih.exceptions import MultipihError

if TYPE_CHECKING:  # pragma: no cover
    import viser

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8080


class ViewerError(MultipihError):
    """The viewer cannot start: viser missing, the port taken, the host not bindable."""


def check_bindable(host: str, port: int) -> None:
    """Raise :class:`ViewerError` if ``host:port`` cannot be listened on now.

    viser itself would silently try the next ports (and hang if none binds), so the viewer
    checks first.
    """
    if not 0 <= port <= 65535:
        raise ViewerError(f"--port: expected 0..65535, got {port}")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except socket.gaierror as exc:
        raise ViewerError(f"--host: cannot resolve {host!r} ({exc.strerror})") from None
    family, _, _, _, addr = infos[0]
    s = socket.socket(family, socket.SOCK_STREAM)
    try:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.bind(addr)
        s.listen(1)
    except OSError as exc:
        if port and exc.errno in (98, 48, 10048):  # EADDRINUSE on Linux, macOS, Windows
            raise ViewerError(
                f"port {port} on {host} is already in use: "
                "pass another with --port (0 picks a free one)"
            ) from None
        raise ViewerError(f"cannot listen on {host}:{port} ({exc.strerror or exc})") from None
    finally:
        s.close()


def start_server(
    host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, label: str = "multipih"
) -> viser.ViserServer:
    """A viser server on ``host:port`` (0 = any free port), z up, quiet.

    Raises:
        ViewerError: viser is not installed, or the address cannot be bound.
    """
    try:
        import viser
    except ImportError as exc:  # pragma: no cover - viser is a core dependency
        raise ViewerError(f"the viewer needs viser (pip install viser): {exc}") from None
    check_bindable(host, port)
    with contextlib.redirect_stdout(io.StringIO()):  # viser's banner: the caller prints the URL
        srv = viser.ViserServer(host=host, port=port, label=label, verbose=False)
    if port and srv.get_port() != port:  # lost a race for the port: viser moved on
        got = srv.get_port()
        srv.stop()
        raise ViewerError(
            f"port {port} on {host} is already in use (viser fell back to {got}): "
            "pass another with --port"
        )
    srv.scene.set_up_direction("+z")
    return srv


def run_javascript(server: viser.ViserServer, source: str) -> None:
    """Run ``source`` in every browser of ``server``, now and when one connects later, and in
    its scene recordings (the HTML export).

    viser 1.1.1 has no public call for this; its ``RunJavascriptMessage`` (how it loads
    plotly.js) does it, and is never culled from the server's message buffer: send a source
    once per server, never per frame.
    """
    from viser import _messages

    server._websock_server.queue_message(_messages.RunJavascriptMessage(source=source))


def notify_all(
    server: viser.ViserServer, title: str, body: str, *, color: str = "blue", seconds: float = 8.0
) -> None:
    """A notification in every connected browser (viser's notifications are per client)."""
    for client in server.get_clients().values():
        client.add_notification(title, body, color=color, auto_close_seconds=seconds)  # type: ignore[call-overload]


def url_of(server: viser.ViserServer) -> str:
    host = server.get_host()
    shown = "127.0.0.1" if host in ("0.0.0.0", "") else host
    if ":" in shown:
        shown = f"[{shown}]"
    return f"http://{shown}:{server.get_port()}/"


__all__ = [
    "DEFAULT_HOST",
    "DEFAULT_PORT",
    "ViewerError",
    "check_bindable",
    "notify_all",
    "run_javascript",
    "start_server",
    "url_of",
]


def serve_until_interrupt() -> None:
    """Block until Ctrl-C (the apps' ``serve_forever``; their threads keep serving)."""
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
