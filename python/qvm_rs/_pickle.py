"""Rebuilders for pickling the extension's classes (Dask ships them to its workers): each
class's ``__reduce__`` names one of these with the keyword arguments that rebuild it."""

from . import _core


def vehicle(params):
    return _core.Vehicle(**params)


def iso8608(params):
    return _core.Iso8608Road(**params)


def half_car(params):
    return _core.HalfCar(**params)


def full_car(params):
    return _core.FullCar(**params)


def cosine_bump(height, start, duration, speed):
    return _core.CosineBump(height, start, duration, speed=speed)
