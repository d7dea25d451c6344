"""The cases of `tendril repro` (repro/README.md), one module per result of the paper; CASES maps
each case's name to its function (runner, size, out) -> reproduced (bool)."""
from .converse import converse
from .converse_sheet import converse_sheet
from .first_contact import first_contact
from .folded_cascade import folded_cascade
from .phase_diagram import phase_diagram
from .phase_diagram_friction import phase_diagram_friction
from .polar_field import injection_vs_uniform, polar_field
from .rigid_sphere import bending_energy, disorder_friction

CASES = {
    "first_contact": first_contact,
    "polar_field": polar_field,
    "injection_vs_uniform": injection_vs_uniform,
    "bending_energy": bending_energy,
    "disorder_friction": disorder_friction,
    "converse": converse,
    "converse_sheet": converse_sheet,
    "folded_cascade": folded_cascade,
    "phase_diagram": phase_diagram,
    "phase_diagram_friction": phase_diagram_friction,
}
