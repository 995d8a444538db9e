"""Every docstring example of the package runs and prints what it shows (in the namespace of
``from qvm_rs import *`` and the module's own, as the examples are written)."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest
import qvm_rs

MODULES = sorted(m.name for m in pkgutil.walk_packages(qvm_rs.__path__, "qvm_rs.")
                 if not m.name.endswith("__main__"))


@pytest.mark.parametrize("name", MODULES)
def test_the_examples_of_a_module_hold(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    public = {n: getattr(qvm_rs, n) for n in qvm_rs.__all__}
    for test in finder.find(module, name, globs={"qvm_rs": qvm_rs, **public, **vars(module)}):
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples of {name} failed (output above)"
