"""How the lab's own arithmetic is done (``world.numerics``; docs/numerics.md).

``portable`` (the default): every operation on the evaluation path is one whose result the
IEEE-754 standard fixes (+ - * /, sqrt, comparisons, rounding to an integer, exact integer
and bit operations), so a genome gives the same bits on every machine:

- the coupling sum sum_j w_ij u_j (eqs. 3-4) is added in a fixed order (a pairwise tree
  whose pairs this module chooses), not by a BLAS kernel that picks its order by CPU;
- exp, sin, cos and tanh are computed here (range reduction, a table, a fixed polynomial),
  not by numpy's CPU-dispatched loops or libm's FMA variants;
- hypot is sqrt(x * x + y * y), and sums across joints or bodies use the same fixed tree.

``native``: numpy's, OpenBLAS's and libm's results as the CPU picks them: how every file made
before ``world.numerics`` existed was evaluated, kept so that those files replay as they did.

The engines' compiled code (chipmunk's cos/sin/pow, Box2D's sinf/cosf) calls libm itself;
the processes the package starts pin libm's variant for that (runs/pinning.py).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from decimal import Decimal, localcontext

import numpy as np


# --- constants, computed in software (Decimal), so the same everywhere ----------------------
def _head(value: float) -> float:
    """``value`` with its mantissa cut to its first 32 bits: k * head is exact for
    |k| < 2^21 (Cody and Waite's range reduction)."""
    mantissa, exponent = math.frexp(value)
    return math.floor(mantissa * 2**32) * 2.0 ** (exponent - 32)


def _split(value: Decimal) -> tuple[float, float, float]:
    """A constant as head + middle + tail, the first two of 32 bits."""
    head = _head(float(value))
    middle = _head(float(value - Decimal(head)))
    return head, middle, float(value - Decimal(head) - Decimal(middle))


def _pi(ctx_digits: int) -> Decimal:
    """pi by Machin's formula, pi = 16 atan(1/5) - 4 atan(1/239)."""
    def atan_inverse(n: int) -> Decimal:
        x = term = Decimal(1) / n
        total, k = x, 1
        while abs(term) > Decimal(10) ** -(ctx_digits + 2):
            term /= -(n * n)
            total += term / (2 * k + 1)
            k += 1
        return total
    return 16 * atan_inverse(5) - 4 * atan_inverse(239)


def _powers(root: Decimal, count: int) -> list[float]:
    """root^j for j < count, as a running product 20 digits finer than the context (a
    power per entry cost 0.4 s at every import); the tests check the table against
    2^(j/2048) taken one by one."""
    with localcontext() as ctx:
        ctx.prec += 20
        values, value = [], Decimal(1)
        for _ in range(count):
            values.append(float(value))
            value *= root
    return values


def _decimal_sincos(x: Decimal) -> tuple[Decimal, Decimal]:
    s, c, term, n = Decimal(0), Decimal(0), Decimal(1), 0
    while n < 60:
        c += term if n % 4 == 0 else -term if n % 4 == 2 else 0
        term = term * x / (n + 1)
        s += term if n % 4 == 0 else -term if n % 4 == 2 else 0
        n += 1
    return s, c


EXP_TABLE = 2048  # e^x = 2^m 2^(j/2048) e^r with |r| <= ln2/4096
EXP_SHIFT = EXP_TABLE.bit_length() - 1
TRIG_TABLE = 32   # sin x from sin/cos of j pi/16 and of |r| <= pi/32
with localcontext() as _ctx:
    _ctx.prec = 60
    _LN2 = Decimal(2).ln()
    _PI = _pi(60)
    _EXP_BITS = np.array(_powers(Decimal(2) ** (Decimal(1) / EXP_TABLE),
                                 EXP_TABLE)).view(np.int64)
    _EXP_INV = float(EXP_TABLE / _LN2)
    _EXP_HEAD = _head(float(_LN2 / EXP_TABLE))
    _EXP_TAIL = float(_LN2 / EXP_TABLE - Decimal(_EXP_HEAD))
    _TRIG_INV = float(Decimal(TRIG_TABLE) / 2 / _PI)
    _TRIG_PARTS = _split(2 * _PI / TRIG_TABLE)
    _TABLE_SIN, _TABLE_COS = (np.array(v) for v in zip(*[
        [float(p) for p in _decimal_sincos(2 * _PI * j / TRIG_TABLE)] for j in range(TRIG_TABLE)]))
_EXP_POLY = [1.0 / math.factorial(n) for n in range(4)]            # error < 4e-17
with localcontext() as _ctx:
    _ctx.prec = 60
    # e^(f ln2/2048) = sum (f ln2/2048)^n / n!, |f| <= 1/2
    _UNIT_POLY = [float((_LN2 / EXP_TABLE) ** n / math.factorial(n)) for n in range(4)]
_SIN_POLY = [(-1) ** n / math.factorial(2 * n + 1) for n in range(1, 5)]  # to r^9
_COS_POLY = [(-1) ** n / math.factorial(2 * n) for n in range(1, 5)]      # to r^8
_SHIFT = 1.5 * 2.0**52  # x + SHIFT - SHIFT rounds x to an integer, which SHIFT's bits hold
_SHIFT_BITS = int(np.array(_SHIFT).view(np.int64))
EXP_LIMITS = (-708.0, 709.0)  # exp clamps its argument here: e^-708 is still a normal number
UNIT_LIMITS = (EXP_LIMITS[0] * _EXP_INV, EXP_LIMITS[1] * _EXP_INV)
UNITS = _EXP_INV  # 2048/ln2: what of_units's argument is scaled by
SMALL_ANGLE = math.pi / TRIG_TABLE


def _horner(coefficients: list[float], x: np.ndarray, out: np.ndarray) -> np.ndarray:
    """c0 + x (c1 + x (c2 + ...)), one IEEE operation per step."""
    np.multiply(x, coefficients[-1], out=out)
    for c in reversed(coefficients[1:-1]):
        out += c
        out *= x
    out += coefficients[0]
    return out


class Exp:
    """Portable e^x for arrays of one shape, in buffers kept between calls (the CPG's
    sigmoid calls it every tick): x = (2048 m + j) ln2/2048 + r, e^x = 2^m 2^(j/2048) e^r,
    2^m 2^(j/2048) assembled from the table's bits, e^r by its Taylor polynomial (to r^3).
    Each step is one numpy call: their number is what it costs."""

    def __init__(self, shape: tuple[int, ...]) -> None:
        self._k, self._r, self._p = np.empty(shape), np.empty(shape), np.empty(shape)
        self._ki, self._j = np.empty(shape, np.int64), np.empty(shape, np.int64)

    def __call__(self, x: np.ndarray, out: np.ndarray) -> np.ndarray:
        k, r, p, ki = self._k, self._r, self._p, self._ki
        np.minimum(x, EXP_LIMITS[1], out=r)   # np.clip's Python wrapper costs 2 of these
        np.maximum(r, EXP_LIMITS[0], out=r)
        np.multiply(r, _EXP_INV, out=k)
        k += _SHIFT
        np.subtract(k.view(np.int64), _SHIFT_BITS, out=ki)  # k = rint(x 2048/ln2)
        k -= _SHIFT
        np.multiply(k, _EXP_HEAD, out=p)
        r -= p
        np.multiply(k, _EXP_TAIL, out=p)
        r -= p
        _horner(_EXP_POLY, r, p)
        return self._scale(p, out)

    def of_units(self, x: np.ndarray, out: np.ndarray) -> np.ndarray:
        """e^(x ln2/2048), for an x already in those units (the CPG's coupling weights
        carry the 2048/ln2): x = k + f with k = rint(x), e^(f ln2/2048) by its Taylor
        polynomial in f. Four calls fewer than e^x."""
        k, f, p, ki = self._k, self._r, self._p, self._ki
        np.minimum(x, UNIT_LIMITS[1], out=f)
        np.maximum(f, UNIT_LIMITS[0], out=f)
        np.add(f, _SHIFT, out=k)
        np.subtract(k.view(np.int64), _SHIFT_BITS, out=ki)
        k -= _SHIFT
        f -= k                                                 # exact: |f| <= 1/2
        _horner(_UNIT_POLY, f, p)
        return self._scale(p, out)

    def _scale(self, p: np.ndarray, out: np.ndarray) -> np.ndarray:
        """out = p 2^m 2^(j/2048), for k = 2048 m + j in the k buffer's integer twin."""
        ki, j = self._ki, self._j
        np.bitwise_and(ki, EXP_TABLE - 1, out=j)
        np.take(_EXP_BITS, j, out=j)
        np.right_shift(ki, EXP_SHIFT, out=ki)
        np.left_shift(ki, 52, out=ki)
        ki += j                                                # bits of 2^m 2^(j/2048)
        np.multiply(p, ki.view(np.float64), out=out)
        return out


def portable_exp(x: np.ndarray) -> np.ndarray:
    x = np.asarray(x, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        return Exp(x.shape)(x, np.empty_like(x))


def portable_sincos(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(sin x, cos x): x = k pi/16 + r, |r| <= pi/32, by the addition formulas from the
    table of sin, cos (k pi/16) and Taylor polynomials in r. Where every |x| <= pi/32 (the
    settle passes' angles), k is 0 and the table is skipped."""
    x = np.asarray(x, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        small = bool(np.abs(x).max(initial=0.0) <= SMALL_ANGLE)
        if small:
            r = x
        else:
            k = x * _TRIG_INV
            k += _SHIFT
            q = (k.view(np.int64) - _SHIFT_BITS) & (TRIG_TABLE - 1)
            k -= _SHIFT
            r = x - k * _TRIG_PARTS[0]
            r -= k * _TRIG_PARTS[1]
            r -= k * _TRIG_PARTS[2]
        r2 = r * r
        sin_r = _sin_from(r, r2)
        cos_r = _horner([1.0, *_COS_POLY], r2, np.empty_like(r2))
        if small:
            return sin_r, cos_r
        ts, tc = _TABLE_SIN[q], _TABLE_COS[q]
        return ts * cos_r + tc * sin_r, tc * cos_r - ts * sin_r


def _sin_from(r: np.ndarray, r2: np.ndarray) -> np.ndarray:
    """sin r = r + r r^2 S(r^2)."""
    p = _horner(_SIN_POLY, r2, np.empty_like(r2))
    p *= r2
    p *= r
    p += r
    return p


def portable_tanh(x: np.ndarray) -> np.ndarray:
    """tanh x = sign(x) (1 - e^-2|x|) / (1 + e^-2|x|): within a few ulp of 1 in absolute
    terms, which is what a target angle needs."""
    x = np.asarray(x, dtype=np.float64)
    t = portable_exp(-2.0 * np.abs(x))
    return np.asarray(np.copysign((1.0 - t) / (1.0 + t), x))


def tree_sum(terms: np.ndarray) -> np.ndarray:
    """The sum of ``terms`` along axis 0 in an order fixed here: term i is added to term
    i + half, and so on down to one (an odd last term waits for the next round)."""
    while len(terms) > 1:
        half = len(terms) // 2
        paired = terms[:half] + terms[half:2 * half]
        terms = np.concatenate([paired, terms[2 * half:]]) if len(terms) % 2 else paired
    return np.asarray(terms[0])


# --- the two numerics -------------------------------------------------------------------------
Coupler = Callable[[np.ndarray, np.ndarray], None]
"""Writes sum_j w_ij u_j (eqs. 3-4) for a batch's u1 and u2, (2, batch, num), into ``out``."""


class Numerics:
    """The lab's arithmetic for one evaluation: native here, ``Portable`` below."""

    name = "native"

    def __repr__(self) -> str:
        return self.name.upper()  # as the module's constants are named

    def exp_into(self, shape: tuple[int, ...]) -> Callable[[np.ndarray, np.ndarray], object]:
        """e^x into ``out``, for arrays of ``shape``."""
        return lambda x, out: np.exp(x, out=out)

    def sincos(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.sin(x), np.cos(x)

    def tanh(self, x: np.ndarray) -> np.ndarray:
        return np.asarray(np.tanh(x))

    def hypot(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.asarray(np.hypot(x, y))

    def scalar_exp(self, x: float) -> float:
        return math.exp(x)

    def scalar_tan(self, x: float) -> float:
        return math.tan(x)

    def total(self, values: list[float]) -> float:
        """The sum of Python floats: sum(), which adds in order on Python 3.11 but
        compensates from 3.12 on."""
        return sum(values)

    def sum_last(self, a: np.ndarray) -> np.ndarray:
        """The sum over the last axis."""
        return np.asarray(a.sum(axis=-1))

    def weighted(self, a: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """a @ weights: the weighted sum over a's last axis."""
        return np.asarray(a @ weights)

    def coupler(self, weights: np.ndarray) -> Coupler:
        """sum_j w_ij u_j for these (batch, num, num) weights: np.matmul, whose order of
        additions OpenBLAS's kernel picks by CPU."""
        wt = np.ascontiguousarray(weights.transpose(0, 2, 1))  # row vector x matrix

        def couple(u: np.ndarray, out: np.ndarray) -> None:
            np.matmul(u[:, :, None, :], wt, out=out[:, :, None, :])
        return couple


class Portable(Numerics):
    name = "portable"

    def exp_into(self, shape: tuple[int, ...]) -> Callable[[np.ndarray, np.ndarray], object]:
        return Exp(shape)

    def sincos(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return portable_sincos(x)

    def tanh(self, x: np.ndarray) -> np.ndarray:
        return portable_tanh(x)

    def hypot(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.asarray(np.sqrt(x * x + y * y))  # sqrt is correctly rounded

    def scalar_exp(self, x: float) -> float:
        return float(portable_exp(np.array(x)))

    def scalar_tan(self, x: float) -> float:
        s, c = portable_sincos(np.array(x))
        return float(s / c)

    def total(self, values: list[float]) -> float:
        return math.fsum(values)  # correctly rounded: one answer on any Python

    def sum_last(self, a: np.ndarray) -> np.ndarray:
        return tree_sum(np.moveaxis(a, -1, 0))

    def weighted(self, a: np.ndarray, weights: np.ndarray) -> np.ndarray:
        return tree_sum(np.moveaxis(a * weights, -1, 0))

    def coupler(self, weights: np.ndarray) -> Coupler:
        """Each term w_ij u_j is one rounding at most (exact for w_ij in {-1, 0, 1}); the
        terms are added in ``tree_sum``'s order, in place, in buffers kept between ticks,
        laid out batch-innermost so that every numpy call runs over long rows."""
        batch, num, _ = weights.shape
        w = np.ascontiguousarray(weights.transpose(2, 1, 0))[:, None]  # (j, 1, i, batch)
        u_j = np.empty((num, 2, 1, batch))
        terms = np.empty((num, 2, num, batch))                        # (j, k, i, batch)

        def couple(u: np.ndarray, out: np.ndarray) -> None:
            np.copyto(u_j[:, :, 0, :], u.transpose(2, 0, 1))
            np.multiply(w, u_j, out=terms)
            n = num
            while n > 1:  # tree_sum's order
                half = n // 2
                np.add(terms[:half], terms[half:2 * half], out=terms[:half])
                if n % 2:
                    terms[half] = terms[2 * half]
                n = half + n % 2
            np.copyto(out, terms[0].transpose(0, 2, 1))
        return couple


def of(name: str) -> Numerics:
    """The numerics called ``name`` (``world.numerics``)."""
    return PORTABLE if name == "portable" else NATIVE


NATIVE = Numerics()
PORTABLE = Portable()


# --- the machine a result was computed on -------------------------------------------------
LIBM_PIN = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4"
"""A GLIBC_TUNABLES entry: glibc's libm takes its SSE2 variants of sin, cos, exp, pow, atan2
(and sinf, cosf...) whatever the CPU, instead of the FMA ones it picks on a CPU with FMA.
It acts only from a process's start (runs/pinning.py sets it for the processes the package
starts)."""


def libm_pinned(environ: dict[str, str] | None = None) -> bool:
    """Whether this process's libm is pinned: glibc on x86-64, started with LIBM_PIN."""
    import os
    import platform

    env = os.environ if environ is None else environ
    return (platform.system() == "Linux" and platform.machine() in ("x86_64", "AMD64")
            and platform.libc_ver()[0] == "glibc"
            and LIBM_PIN in env.get("GLIBC_TUNABLES", "").split(":"))


@functools.lru_cache(maxsize=1)
def machine() -> dict[str, str]:
    """What a result computed here depends on beyond genome and config: the CPU, the C
    library and whether its libm is pinned, and the numeric libraries' versions."""
    import platform

    libc, version = platform.libc_ver()
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    return {"cpu": cpu, "arch": platform.machine(), "system": platform.system(),
            "libc": f"{libc} {version}".strip() or "unknown",
            "libm": "pinned" if libm_pinned() else "as the CPU picks",
            "python": platform.python_version(), "numpy": np.__version__}


def cpu_dependent(numerics: str, made_on: dict[str, str]) -> bool:
    """Whether a result may come out differently on another CPU: native numerics, or an
    engine whose libm was not pinned (or an unrecorded machine)."""
    return numerics == "native" or made_on.get("libm") != "pinned"


def machine_note(numerics: str, made_on: dict[str, str]) -> str | None:
    """Why a saved result may not replay to its bits here, in a line, or None: it was made
    with CPU-dependent numerics (cpu_dependent) on another or an unrecorded machine."""
    if not cpu_dependent(numerics, made_on) or made_on == machine():
        return None
    why = ("native numerics" if numerics == "native" else
           "portable numerics, but the engine's libm not pinned")
    where = f"on {made_on['cpu']} ({made_on.get('libc', '?')}, numpy {made_on.get('numpy', '?')})" \
        if made_on.get("cpu") else "on a machine it does not record"
    return f"it was computed with CPU-dependent numerics ({why}) {where}; here it may " \
           f"replay differently (docs/numerics.md)"
