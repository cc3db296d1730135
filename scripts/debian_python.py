# SPDX-License-Identifier: AGPL-3.0-or-later
"""For the benchmark scripts: import a module that Debian packages, re-running the script under
Debian's /usr/bin/python3 once when the current interpreter lacks it (pyenv shims shadow the
Debian python3 that has python3-numpy, python3-pywt, python3-vtk9)."""
import importlib
import os
import sys


def require(module, package):
    """The imported \\p module; else re-exec under /usr/bin/python3, else exit naming \\p package."""
    try:
        return importlib.import_module(module)
    except ImportError:
        if os.path.exists("/usr/bin/python3") and not os.environ.get("SW_BENCH_REEXEC"):
            os.environ["SW_BENCH_REEXEC"] = "1"
            os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
        sys.exit(f"{os.path.basename(sys.argv[0])} needs {module} (apt-get install {package})")
