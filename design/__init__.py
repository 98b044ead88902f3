"""hinfgen design: arm description -> CasADi derivation -> deterministic IR.

The IR records floating-point results of NumPy and SciPy (P, β*, the sampling analysis) to the
last bit, so the same arm file must give the same bytes on every x86-64 machine. OpenBLAS and
NumPy pick their kernels by the CPU they run on, and AVX-512 kernels round differently from
AVX2 ones. Before either library is loaded, this package pins both to their AVX2 (x86-64-v3)
kernels and OpenBLAS to one thread, unless the caller has set the variables already.
"""

import os as _os

_os.environ.setdefault("OPENBLAS_CORETYPE", "Haswell")
_os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
_os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", "X86_V4 AVX512_ICL AVX512_SPR")

__version__ = "0.1.0"
