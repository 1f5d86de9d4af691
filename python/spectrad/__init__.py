"""spectrad: spectral radiometry, colour science and BRDFs from first principles.

Wavelengths are in nm and every spectral density is per nm; directions point away from the
surface (local frame: normal +z). numpy arrays go in and out, vectorised over leading axes.
Bad input raises ValueError with the library's message (source, line, field). The guide is
docs/python.md; every function's docstring states its units and cites its formula.
"""
try:
    import numpy as _np  # noqa: F401  (the compiled core returns numpy arrays)
except ImportError as e:  # pragma: no cover - depends on the interpreter
    import sys as _sys
    raise ImportError(
        f"spectrad needs numpy, which {_sys.executable} lacks: use the interpreter the module was "
        "built for (Debian's /usr/bin/python3 with python3-numpy; `make deps` installs it)") from e

from ._core import *  # noqa: F401,F403
from ._core import __doc__ as _core_doc  # noqa: F401
from ._core import __version__  # noqa: F401  (CHANGELOG.md's newest release; = spectrad --version)

__all__ = [n for n in dir() if not n.startswith("_")]
