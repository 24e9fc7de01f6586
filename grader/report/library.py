"""The plotting library a report draws with, and where the page finds it.

Reports draw with plotly.js. Two builds of it serve:

- the "gl3d" partial bundle (the 2D scatter traces and scatter3d, which is all the
  report uses; 1.75 MB against the full bundle's 4.8 MB), as the npm package
  plotly.js-gl3d-dist-min ships it. It is a third-party file, so the repository does
  not hold it: ``.ci/install`` fetches it into ``vendor/`` with ``vendor/fetch.sh``
  (npm), and this module refuses it unless its SHA-256 is the pinned one. The kit and
  the Gradescope zip, built from an installed checkout, carry it from there.
- where it was not fetched (a student's pip-only install without npm), the plotly
  Python package's own whole plotly.min.js, a dependency already installed: the
  report draws the same, at about twice the size (its deflated text is 1.96 MB).

``ACTIVE`` is the one this process uses, chosen once: the bundle when its file is
there, else the whole library.

A page gets the library in one of three placements:

- ``INLINE``: deflated and base64-encoded inside the page (0.74 MB with the bundle). One
  portable file, for the layouts that write a single report (selftest, run, a grade of
  one, Gradescope).
- ``shared(up)``: the page loads ``<up>/SHARED_FILE``, written once per output directory
  by ``write_shared_library`` (the class layout, the queue). The file holds the same
  compressed text; the page checks its SHA-256 against the one the report was made with
  before running it (browsers refuse ``integrity=`` on file:// pages), and says which file
  it misses when the report was copied away from it.
- ``LEGACY``: the plotly package's whole plotly.min.js inline and the figure data
  unpacked: the layout before reports were shrunk, kept so bench/bench_report.py can
  measure the two side by side.
"""
from __future__ import annotations

import base64
import functools
import hashlib
import importlib.metadata
import importlib.util
import zlib
from dataclasses import dataclass
from pathlib import Path

from ..atomic import write_bytes_atomic

VENDOR_DIR = Path(__file__).with_name("vendor")
BUNDLE = VENDOR_DIR / "plotly-gl3d.min.js"
PINNED_VERSION = "4.1.1"
PINNED_SHA256 = "aab04dcd9c103a92b18723f8c837712fe820f325d0bcd2421e415e8124a75b9f"


def _plotly_min_js() -> Path | None:
    """The plotly package's package_data/plotly.min.js, found without importing plotly."""
    spec = importlib.util.find_spec("plotly")
    if spec is None or not spec.submodule_search_locations:
        return None
    path = Path(list(spec.submodule_search_locations)[0]) / "package_data" / "plotly.min.js"
    return path if path.is_file() else None


@dataclass(frozen=True)
class Library:
    """One build of plotly.js: flavour ("gl3d" or "full"), version, file, SHA-256 of its bytes."""

    flavour: str
    version: str
    path: Path | None
    sha256: str

    @property
    def name(self) -> str:
        return f"plotly.js ({self.flavour}) v{self.version}"


def _choose() -> Library:
    if BUNDLE.exists():  # checked against the pin when it is read (bundle_bytes)
        return Library("gl3d", PINNED_VERSION, BUNDLE, PINNED_SHA256)
    path = _plotly_min_js()
    try:
        version = importlib.metadata.version("plotly")
    except importlib.metadata.PackageNotFoundError:
        version = "unknown"
    digest = hashlib.sha256(path.read_bytes()).hexdigest() if path else ""
    return Library("full", version, path, digest)


ACTIVE = _choose()
BUNDLE_VERSION = ACTIVE.version
BUNDLE_SHA256 = ACTIVE.sha256
# Versioned by the library's build, version and content: reports of another grader
# version that draw with another library find their own file beside this one.
SHARED_FILE = f"quadgrader-plotly-{ACTIVE.flavour}-{BUNDLE_VERSION}-{BUNDLE_SHA256[:12]}.js"
SHARED_GLOBAL = "quadgraderLibrary"  # the shared file's only global: name -> payload


class ReportError(RuntimeError):
    """The report cannot be built (e.g. the plotting library is missing or altered)."""


@dataclass(frozen=True)
class Placement:
    """Where a report's page finds its plotting library.

    kind: "inline", "shared" or "legacy" (see the module docstring).
    up: for "shared", the URL path from the report's directory to the directory that
        holds SHARED_FILE, e.g. ".." for OUT/<name>/index.html beside OUT/SHARED_FILE.
    """

    kind: str
    up: str = ""

    def __post_init__(self):
        if self.kind not in ("inline", "shared", "legacy"):
            raise ValueError(f"library placement {self.kind!r}: choose inline, shared or legacy")
        if self.kind == "shared" and (not self.up or self.up.startswith("/") or "\\" in self.up):
            raise ValueError(f"a shared library needs a relative directory such as '..', got {self.up!r}")

    @property
    def src(self) -> str:
        """The relative URL of the shared file, from the report's directory."""
        return f"{self.up.rstrip('/')}/{SHARED_FILE}" if self.kind == "shared" else ""


INLINE = Placement("inline")
LEGACY = Placement("legacy")


def shared(up: str = "..") -> Placement:
    return Placement("shared", up)


@functools.lru_cache(maxsize=1)
def bundle_bytes() -> bytes:
    """The active library's bytes, checked against its SHA-256 (the pin, for the bundle)."""
    lib = ACTIVE
    if lib.path is None:
        raise ReportError("the HTML report needs a plotting library: neither plotly.js's gl3d bundle "
                          f"({BUNDLE}, fetched by .ci/install with grader/report/vendor/fetch.sh) nor the "
                          "plotly package's plotly.min.js is there; install the project's dependencies: "
                          "python3 -m pip install -e .")
    try:
        data = lib.path.read_bytes()
    except FileNotFoundError:
        raise ReportError(f"the HTML report's plotting library {lib.path} went missing while grading; "
                          "fetch it again with grader/report/vendor/fetch.sh") from None
    digest = hashlib.sha256(data).hexdigest()
    if digest != lib.sha256:
        raise ReportError(f"{lib.path} has SHA-256 {digest}, not the pinned {lib.sha256}: the file was "
                          "changed; fetch it again with grader/report/vendor/fetch.sh (and update "
                          "PINNED_SHA256 in grader/report/library.py only for a deliberate upgrade)")
    return data


@functools.lru_cache(maxsize=1)
def bundle_payload() -> str:
    """The bundle deflated (zlib format, what the browser's DecompressionStream('deflate')
    reads) and base64-encoded: the text that travels inline or in the shared file."""
    return base64.b64encode(zlib.compress(bundle_bytes(), 9)).decode("ascii")


def shared_library_text() -> str:
    """The whole shared file: a comment naming what it is, and one assignment."""
    return (f"/* {SHARED_FILE}: {ACTIVE.name}, MIT licence, deflated and base64-encoded\n"
            f"   for the quadgrader reports beside it; SHA-256 of the library {BUNDLE_SHA256} */\n"
            f'(self.{SHARED_GLOBAL} = self.{SHARED_GLOBAL} || {{}})["{SHARED_FILE}"] = "{bundle_payload()}";\n')


def write_shared_library(directory: Path) -> Path:
    """Write ``directory``/SHARED_FILE unless it already holds exactly that; returns its path."""
    path = Path(directory) / SHARED_FILE
    text = shared_library_text().encode("ascii")
    try:
        if path.read_bytes() == text:
            return path
    except OSError:
        pass
    write_bytes_atomic(path, text)
    return path


@functools.lru_cache(maxsize=1)
def full_plotly_js() -> str:
    """The plotly package's whole plotly.min.js (for the LEGACY layout), read without
    importing plotly, with "</script" made harmless for inlining."""
    path = _plotly_min_js()
    if path is None:
        raise ReportError("the legacy report layout needs the plotly package's bundled plotly.min.js; "
                          "install the project's dependencies: python3 -m pip install -e .")
    return path.read_text(encoding="utf-8").replace("</script", "<\\/script")



def check_bundle() -> int:
    """0 when the pinned gl3d bundle is in place (what .ci/install checks before it
    fetches), else 1, having printed why."""
    if not BUNDLE.exists():
        print(f"{BUNDLE} is missing: reports draw with {ACTIVE.name}; fetch the bundle with "
              "bash grader/report/vendor/fetch.sh 4.1.1")
        return 1
    digest = hashlib.sha256(BUNDLE.read_bytes()).hexdigest()
    if digest != PINNED_SHA256:
        print(f"{BUNDLE} has SHA-256 {digest}, not the pinned {PINNED_SHA256}: fetch it again")
        return 1
    print(f"{BUNDLE}: {ACTIVE.name}, SHA-256 as pinned")
    return 0
