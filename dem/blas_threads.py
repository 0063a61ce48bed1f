"""Single-threaded BLAS by default for the command line (imported before NumPy/SciPy).

The Numba kernels run single-threaded unless ``NUMBA_NUM_THREADS`` asks for more (Snakemake runs one job
per core). SciPy's SuperLU triangular solves and NumPy's ``dot`` call OpenBLAS, which otherwise starts one
thread per core: on a machine whose cores are busy with other jobs those threads spin and wait, which
nearly doubles the CPU time of a thesis-scale 4PB fatigue run. So the BLAS libraries get the same thread
count as Numba: ``NUMBA_NUM_THREADS`` when it is set, else 1. A variable the user has set
(``OPENBLAS_NUM_THREADS``, ``MKL_NUM_THREADS``) wins. It only has an effect before NumPy is first
imported, hence the import at the top of ``dem.__main__`` and ``dem.cli``.
"""
import os

BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def default_blas_threads(environ=os.environ) -> dict:
    """Set every unset variable of BLAS_VARIABLES to NUMBA_NUM_THREADS (or "1"); return the values."""
    n = environ.get("NUMBA_NUM_THREADS", "1")
    for key in BLAS_VARIABLES:
        environ.setdefault(key, n)
    return {key: environ[key] for key in BLAS_VARIABLES}


default_blas_threads()
