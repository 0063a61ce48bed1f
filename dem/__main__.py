import sys

import dem.blas_threads  # noqa: F401  (before NumPy: single-threaded BLAS by default)
from dem.cli import main

sys.exit(main())
