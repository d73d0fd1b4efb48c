"""Vessel models by name. Imported lazily so one model's dependencies never load another's."""
import importlib

from .base import ParameterError

MODELS = {
    'rov': 'vessel_sim.models.rov:RovModel',
    'submarine': 'vessel_sim.models.submarine:SubmarineModel',
    'ship': 'vessel_sim.models.ship:ShipModel',
    'hydrofoil': 'vessel_sim.models.hydrofoil:HydrofoilModel',
}


def model_class(name):
    if name not in MODELS:
        raise ParameterError('vessel', name, 'one of ' + ', '.join(sorted(MODELS)))
    module, cls = MODELS[name].split(':')
    return getattr(importlib.import_module(module), cls)
