"""ttlib.derivation_cache: the stored derivations equal fresh ones; stale entries are re-derived."""
import json

import pytest
import sympy as sp

from ttlib import derivation_cache as C
from ttlib import kane as K
from ttlib import symbolic as S

CACHED = {
    "symbolic_euler_accelerations": (S._derive_euler_accelerations, S._EULER_DEPENDS),
    "symbolic_integral_time_derivatives": (S._derive_integral_time_derivatives,
                                           S._EULER_DEPENDS + (S._derive_euler_accelerations,
                                                               S.integral_expressions)),
    "kane_plain_system": (K._derive_plain_system, (K.kane_system, K.plain_symbols)),
    "kane_accelerations": (K._derive_kane_accelerations, (K.kane_system, K.plain_symbols, K._derive_plain_system)),
}


def _same(a, b):
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, sp.MatrixBase):
        return a.shape == b.shape and all(_same(x, y) for x, y in zip(a, b))
    return a == b or sp.expand(a - b) == 0


@pytest.mark.parametrize("name", sorted(CACHED))
def test_committed_cache_is_current(name):
    """The files in the package carry the current fingerprint (so no run re-derives)."""
    derive, depends = CACHED[name]
    stored = json.loads(C.cache_path(name).read_text())
    assert stored["fingerprint"] == C.fingerprint(derive, depends)


@pytest.mark.parametrize("name", sorted(CACHED))
def test_cache_equals_fresh_derivation(name):
    derive, _ = CACHED[name]
    stored = C.decode(json.loads(C.cache_path(name).read_text())["value"])
    assert _same(stored, derive())


def test_public_functions_read_the_cache():
    acc = S.euler_accelerations()
    assert set(acc) == {"theta_ddot", "phi_ddot", "omega3_dot", "symbols"}
    assert S.integral_time_derivatives() == {"D": 0, "lambda": 0, "E": 0}
    M, F = K._plain_system()
    assert M.shape == (5, 5) and F.shape == (5, 1)


def test_stale_fingerprint_triggers_fresh_derivation(tmp_path):
    calls = []

    def derive():
        calls.append(1)
        return {"x": sp.Symbol("x", positive=True) ** 2, "m": sp.Matrix([[1, sp.pi]]), "t": (sp.S(1), [sp.S(2)])}

    first = C.cached("toy", derive, directory=tmp_path)
    second = C.cached("toy", derive, directory=tmp_path)
    assert len(calls) == 1 and _same(first, second)
    assert second["x"].free_symbols.pop().is_positive          # assumptions survive
    path = C.cache_path("toy", tmp_path)
    data = json.loads(path.read_text())
    data["fingerprint"] = "0" * 64
    data["value"] = C.encode({"x": sp.S(0), "m": sp.Matrix([[0, 0]]), "t": (sp.S(0), [sp.S(0)])})
    path.write_text(json.dumps(data))
    third = C.cached("toy", derive, directory=tmp_path)
    assert len(calls) == 2 and _same(third, first)                # stale -> fresh, not the stored zeros
    assert json.loads(path.read_text())["fingerprint"] == C.fingerprint(derive)


def test_fingerprint_depends_on_source_and_dependencies():
    def f():
        return 1

    def g():
        return 2
    assert C.fingerprint(f) != C.fingerprint(g)
    assert C.fingerprint(f) != C.fingerprint(f, (g,))
    assert len(C.fingerprint(f)) == 64


def test_corrupt_file_is_re_derived(tmp_path):
    C.cache_path("bad", tmp_path).write_text("{not json")
    assert C.cached("bad", lambda: sp.S(3), directory=tmp_path, write=False) == 3


def test_round_trip_of_mechanics_objects():
    th = sp.Function("theta")(sp.Symbol("t", real=True))
    value = {"e": sp.sin(th).diff(), "l": [sp.Rational(1, 3)], "M": sp.Matrix([[th, 1]])}
    back = C.decode(json.loads(json.dumps(C.encode(value))))
    assert _same(back, value) and isinstance(back["M"], sp.MutableDenseMatrix)


def test_errors():
    with pytest.raises(ValueError, match="value: cannot store"):
        C.encode(object())
    with pytest.raises(ValueError, match="value: dict keys must be str"):
        C.encode({1: sp.S(1)})
    with pytest.raises(ValueError, match="value: its srepr does not evaluate back"):
        C.encode(sp.Function("f", real=True)(sp.Symbol("t")))
    with pytest.raises(ValueError, match="data: not an encoded derivation"):
        C.decode([1])
    with pytest.raises(ValueError, match="data: unknown kind"):
        C.decode({"set": []})
    with pytest.raises(ValueError, match="name: must be a non-empty identifier"):
        C.cache_path("../x")



def _function_f(tmp_path, name, source):
    import importlib.util
    path = tmp_path / f"{name}.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.f


def test_fingerprint_ignores_docstrings_and_comments_but_not_code(tmp_path):
    one = _function_f(tmp_path, "one", 'def f():\n    """One docstring."""\n    return 1 + 1  # a comment\n')
    other = _function_f(tmp_path, "other", 'def f():\n    """Another,\n\n    longer.\n    """\n'
                        '    # another comment\n    return 1 + 1\n')
    changed = _function_f(tmp_path, "changed", 'def f():\n    """One docstring."""\n    return 1 + 2\n')
    assert C._code_of(one) == C._code_of(other)
    assert C._code_of(one) != C._code_of(changed)
    assert "docstring" not in C._code_of(one)
