"""The explorer's local web server: the page, its script, Plotly's JavaScript, and a JSON API
over :class:`~qvm_rs.explore.compute.Explorer` (standard library ``http.server``, threaded)."""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
import webbrowser
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any, Callable

from .compute import Explorer
from .settings import options

STATIC = Path(__file__).with_name("static")

#: The files the page loads, by path, with their content types.
_FILES = {"/": ("index.html", "text/html; charset=utf-8"),
          "/explore.js": ("explore.js", "text/javascript; charset=utf-8"),
          "/explore.css": ("explore.css", "text/css; charset=utf-8")}


def plotly_js() -> Path:
    """Plotly's JavaScript as the ``plotly`` package ships it (the ``explore`` extra)."""
    spec = importlib.util.find_spec("plotly")
    if spec is None or spec.origin is None:
        raise RuntimeError("the explorer draws with plotly's JavaScript: pip install 'qvm-rs[explore]' (or plotly)")
    path = Path(spec.origin).parent / "package_data" / "plotly.min.js"
    if not path.is_file():
        raise RuntimeError(f"plotly is installed but has no {path.name} at {path.parent}")
    return path


def _handler(explorer: Explorer, plotly: Path, quiet: bool) -> type[BaseHTTPRequestHandler]:
    api: dict[str, Callable[[dict[str, Any]], dict[str, Any]]] = {
        "/api/run": explorer.run, "/api/bound": explorer.bound, "/api/front": explorer.front}

    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def _send(self, status: int, body: bytes, content_type: str, cache: bool = False) -> None:
            self.send_response(status)
            self.send_header("Content-Type", content_type)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "max-age=86400" if cache else "no-store")
            self.end_headers()
            self.wfile.write(body)

        def _json(self, status: int, value: Any) -> None:
            self._send(status, json.dumps(value, allow_nan=False).encode(), "application/json")

        def do_GET(self) -> None:
            path = self.path.split("?", 1)[0]
            if path in _FILES:
                name, kind = _FILES[path]
                self._send(HTTPStatus.OK, (STATIC / name).read_bytes(), kind)
            elif path == "/plotly.min.js":
                self._send(HTTPStatus.OK, plotly.read_bytes(), "text/javascript; charset=utf-8", cache=True)
            elif path == "/api/options":
                self._json(HTTPStatus.OK, options())
            else:
                self._json(HTTPStatus.NOT_FOUND, {"error": f"no page {path}"})

        def do_POST(self) -> None:
            path = self.path.split("?", 1)[0]
            if path not in api:
                self._json(HTTPStatus.NOT_FOUND, {"error": f"no API {path}"})
                return
            try:
                length = int(self.headers.get("Content-Length", "0"))
                settings = json.loads(self.rfile.read(length) or b"{}")
                self._json(HTTPStatus.OK, api[path](settings))
            except (ValueError, TypeError) as e:  # bad settings: the page shows the message
                self._json(HTTPStatus.BAD_REQUEST, {"error": str(e)})
            except RuntimeError as e:
                self._json(HTTPStatus.INTERNAL_SERVER_ERROR, {"error": str(e)})

        def log_message(self, format: str, *args: Any) -> None:
            if not quiet:
                super().log_message(format, *args)

    return Handler


def server(host: str = "127.0.0.1", port: int = 0, *, quiet: bool = True) -> ThreadingHTTPServer:
    """The explorer's server, bound but not yet serving.

    Parameters
    ----------
    host : str
        The address to listen on; loopback by default.
    port : int
        The port; 0 takes a free one (``httpd.server_address[1]`` tells which).
    quiet : bool
        Leave requests unlogged (True), or log each on stderr.

    Returns
    -------
    http.server.ThreadingHTTPServer
        Call its ``serve_forever()`` (in a thread, to go on meanwhile) and ``shutdown()``.

    Raises
    ------
    RuntimeError
        Where plotly, whose JavaScript the page draws with, is not installed.

    Examples
    --------
    >>> import threading
    >>> httpd = server(port=0)
    >>> threading.Thread(target=httpd.serve_forever, daemon=True).start()
    >>> httpd.shutdown(); httpd.server_close()
    """
    httpd = ThreadingHTTPServer((host, port), _handler(Explorer(), plotly_js(), quiet))
    httpd.daemon_threads = True
    return httpd


def main(argv: list[str] | None = None) -> int:
    """``python -m qvm_rs.explore``: serve the explorer until interrupted."""
    parser = argparse.ArgumentParser(prog="python -m qvm_rs.explore",
                                     description="qvm's interactive design explorer, a local web app")
    parser.add_argument("--host", default="127.0.0.1", help="address to listen on (default: loopback only)")
    parser.add_argument("--port", type=int, default=8050, help="port (0: a free one; default: 8050)")
    parser.add_argument("--open", action="store_true", help="open the page in the default browser")
    parser.add_argument("--log", action="store_true", help="log every request on stderr")
    a = parser.parse_args(argv)
    if not 0 <= a.port <= 65535:
        parser.error(f"--port: {a.port} is not a port (0 to 65535)")
    try:
        httpd = server(a.host, a.port, quiet=not a.log)
    except (RuntimeError, OSError) as e:
        print(f"qvm explorer: {e}", file=sys.stderr)
        return 2
    url = f"http://{a.host}:{httpd.server_address[1]}/"
    print(f"qvm explorer at {url} (Ctrl-C stops it)", flush=True)
    if a.open:
        webbrowser.open(url)
    try:
        httpd.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        httpd.server_close()
    return 0
