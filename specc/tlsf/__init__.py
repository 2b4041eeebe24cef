"""SYNTCOMP's TLSF: write a GR(1) game as LTL (``write_tlsf``) and read the GR(1) fragment of
TLSF back into a game (``read_tlsf``, ``parse_tlsf``). See ``specc.tlsf.writer`` for the
translation and ``specc.tlsf.encoding`` for the bit encoding of integers."""

from specc.tlsf.reader import parse_tlsf, read_tlsf
from specc.tlsf.writer import write_tlsf

__all__ = ["write_tlsf", "read_tlsf", "parse_tlsf"]
