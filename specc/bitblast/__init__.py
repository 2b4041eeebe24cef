"""Bit-blasting: lower IR expressions (``specc.ir.expr``) to BDDs (``specc.bdd``).

- ``encoding``: how a variable's values are spelled in bits (offset binary), ``var_bits``,
  ``bits_cube``.
- ``blaster``: ``BitBlaster``, which declares a game's bits and lowers formulas over them.
- ``order``: the static variable orders (``ORDERS``), including the support-based interleaving.
"""

from specc.bitblast.blaster import BitBlaster, IntVec
from specc.bitblast.encoding import bits_cube, nbits, var_bits
from specc.bitblast.order import ORDERS

__all__ = ["BitBlaster", "ORDERS", "IntVec", "bits_cube", "nbits", "var_bits"]
