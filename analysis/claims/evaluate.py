"""Every claim of the homework, in the order the report lists them."""
from __future__ import annotations

from analysis.claims.build import claim_a, claim_b, claim_h
from analysis.claims.claim import Claim, Frames
from analysis.claims.cutoff import claim_c
from analysis.claims.structure import claim_i
from analysis.claims.thin_boxes import claim_g
from analysis.claims.trace import claim_d, claim_e, claim_f
from analysis.load.registries import Registries
from analysis.claims.footprint import claim_k
from analysis.claims.one_sample import claim_l
from analysis.claims.scaling import claim_j


def evaluate(frames: Frames, registries: Registries | None) -> list[Claim]:
    """registries: as the results recorded them (None when no results file is present)."""
    return [claim_a(frames), claim_b(frames), claim_c(frames), claim_d(frames), claim_e(frames),
            claim_f(frames), claim_g(frames), claim_h(frames), claim_i(frames, registries),
            claim_j(frames), claim_k(frames), claim_l(frames, registries)]
