"""Every public function and class of qvm_rs has a numpydoc docstring, as numpydoc's own
validator reads it: a one-line summary, every parameter documented, Returns (functions) or
Attributes (results), and an Examples section with a doctest (tests/test_doctests.py runs it)."""

from __future__ import annotations

import dataclasses
import inspect

import pytest
import qvm_rs
from numpydoc.docscrape import NumpyDocString
from numpydoc.validate import validate

#: The codes every public function and class is held to (numpydoc's, numpydoc/validate.py).
CODES = frozenset((
    "GL08",  # no docstring
    "GL06",  # a section numpydoc does not know
    "GL07",  # sections out of numpydoc's order
    "SS01",  # no summary
    "SS03",  # the summary does not end with a period
    "SS06",  # the summary takes more than one line
    "PR01",  # a parameter of the signature not documented
    "PR02",  # a documented parameter the signature does not have
    "PR03",  # the parameters documented out of the signature's order
    "PR07",  # a parameter without a description
    "RT01",  # no Returns section (numpydoc checks it for functions only)
    "RT03",  # a return value without a description
    "EX01",  # no Examples section
))

#: The result classes: built by the functions that return them, from the core's output (their
#: constructors take that output, or for a dataclass its fields), so their data are documented
#: under Attributes; PR01, PR02 and PR03 would ask for them as constructor parameters instead.
#: A dataclass's fields are checked against its Attributes below.
RESULT_EXCLUDED = frozenset(("PR01", "PR02", "PR03"))

CALLABLES = sorted(n for n in qvm_rs.__all__ if callable(getattr(qvm_rs, n)))
RESULTS = [n for n in CALLABLES if inspect.isclass(getattr(qvm_rs, n)) and n.endswith("Result")]


def _codes(name: str) -> frozenset[str]:
    return CODES - RESULT_EXCLUDED if name in RESULTS else CODES


def test_every_public_callable_is_a_function_or_a_class():
    # Constants (tuples, dicts, floats) are skipped; numpydoc validates functions and classes.
    odd = [n for n in CALLABLES if not (inspect.isfunction(getattr(qvm_rs, n)) or inspect.isclass(getattr(qvm_rs, n)))]
    assert not odd, odd


@pytest.mark.parametrize("name", CALLABLES)
def test_the_docstring_of_a_public_name_is_numpydoc(name):
    # By the module that defines it (qvm_rs.dyno.dyno): numpydoc imports a dotted name as a
    # module first, and qvm_rs.dyno and qvm_rs.roads are modules as well as functions.
    obj = getattr(qvm_rs, name)
    found = validate(f"{obj.__module__}.{obj.__qualname__}")
    errors = [(code, message) for code, message in found["errors"] if code in _codes(name)]
    assert not errors, "\n".join(f"qvm_rs.{name}: {code} {message}" for code, message in errors)


@pytest.mark.parametrize("name", CALLABLES)
def test_the_examples_of_a_public_name_are_doctests(name):
    examples = NumpyDocString(inspect.getdoc(getattr(qvm_rs, name)) or "")["Examples"]
    doctests = [line for line in examples if line.lstrip().startswith(">>> ")]
    assert doctests, f"qvm_rs.{name}: no doctest in its Examples"


@pytest.mark.parametrize("name", RESULTS)
def test_a_result_documents_its_data_as_attributes(name):
    cls = getattr(qvm_rs, name)
    documented = {n.strip() for p in NumpyDocString(inspect.getdoc(cls))["Attributes"]
                  for n in p.name.split(",")}
    assert documented, f"qvm_rs.{name}: no Attributes section"
    if dataclasses.is_dataclass(cls):
        missing = [f.name for f in dataclasses.fields(cls) if f.name not in documented]
        assert not missing, f"qvm_rs.{name}: fields not under Attributes: {missing}"
