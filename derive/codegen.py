"""Print the derived expressions as Numba source (one generator class for one backend).

Layout of a generated kernel (signature ``rotpend.nbtypes.KERNEL_SIG``)::

    @numba.njit(cache=True)
    def statics(x, xd, par, eta, wts, B, tip, out):
        <unpack coordinates, parameters and tip values used>
        I0 = 0.0; ...                       # one accumulator per distinct integral
        for k in range(eta.shape[0]):       # Gauss-Legendre nodes, given at run time
            <unpack node values phi_i, phi_i', phi_i'' used>
            <cse temporaries of all integrands at once>
            I0 += wts[k] * (...)
        <cse temporaries of all outputs at once>
        out[0] = ...                        # element by element, no array literals

Integrals over [0, eta_A] become sums over the nodes ``eta`` with weights ``wts``
(already scaled by eta_A / 2), so the node count is a run-time accuracy knob.
"""
from __future__ import annotations

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from .energies import PARAMS


class _NumbaPrinter(PythonCodePrinter):
    """Python printer with plain ``math``-style names and cheap half-integer powers."""

    def _print_Function(self, expr):
        name = expr.func.__name__
        if name in ("sin", "cos", "tan", "exp", "log", "sqrt", "sinh", "cosh"):
            return f"{name}({', '.join(self._print(a) for a in expr.args)})"
        return super()._print_Function(expr)

    def _print_Pow(self, expr, rational=False):
        b, e = expr.as_base_exp()
        bs = self.parenthesize(b, 100)  # always parenthesise compound bases
        if e.is_Integer:
            k = int(e)
            if k == -1:
                return f"(1.0/{bs})"
            if k < 0:
                return f"(1.0/{bs}**{-k})"
            return f"{bs}**{k}"
        if e.is_Rational and e.q == 2:
            p = int(e.p)
            root = f"sqrt({self._print(b)})"
            if p == 1:
                return root
            if p == -1:
                return f"(1.0/{root})"
            if p < 0:
                return f"(1.0/{root}**{-p})"
            return f"{root}**{p}"
        if e.is_Rational:
            return f"{bs}**({float(e)!r})"
        return f"{bs}**{self.parenthesize(e, 100)}"

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Half(self, expr):
        return "0.5"


class NumbaGenerator:
    """Turn a scene's derived kernels into the source text of one Numba module.

    Parameters
    ----------
    scene : derive.scenes.Scene
    derived : dict
        Output of :func:`derive.equations.derive`.
    """

    def __init__(self, scene, derived):
        self.scene = scene
        self.S = derived["symbols"]
        self.x = derived["x"]
        self.xd = derived["xd"]
        self.kernels = derived["kernels"]
        self.printer = _NumbaPrinter({"fully_qualified_modules": False})
        S = self.S
        # Tip values: phi_i^{(d)}(eta_A) -> symbols tip_d_i.
        self.tip_syms = {}
        for i, f in enumerate(S.phi):
            self.tip_syms[f(S.eA)] = sp.Symbol(f"tip0_{i}")
            for d in (1, 2, 3, 4):
                self.tip_syms[sp.Derivative(f(S.eA), (S.eA, d))] = sp.Symbol(f"tip{d}_{i}")
        # Node values: phi_i^{(d)}(eta) -> symbols b_d_i.
        self.node_syms = {}
        for i, f in enumerate(S.phi):
            self.node_syms[f(S.eta)] = sp.Symbol(f"b0_{i}")
            for d in (1, 2, 3):
                self.node_syms[sp.Derivative(f(S.eta), (S.eta, d))] = sp.Symbol(f"b{d}_{i}")

    # ------------------------------------------------------------------ helpers
    def _p(self, e):
        return self.printer.doprint(e)

    def _tipify(self, e):
        e = e.replace(lambda a: isinstance(a, sp.Subs), lambda a: a.doit())
        return e.xreplace(self.tip_syms)

    def _unpack(self, used):
        """Assignments for the coordinates, velocities and parameters in ``used``."""
        lines = []
        S = self.S
        for j, v in enumerate(self.x):
            if v in used:
                lines.append(f"{v} = x[{j}]")
        for j, v in enumerate(self.xd):
            if v in used:
                lines.append(f"{v} = xd[{j}]")
        for j, name in enumerate(PARAMS):
            v = S.par[name]
            if v in used and v not in self.x:
                lines.append(f"{name} = par[{j}]")
        for i in range(S.n):
            for d in range(4):
                v = sp.Symbol(f"tip{d}_{i}")
                if v in used:
                    lines.append(f"{v} = tip[{d}, {i}]")
            if sp.Symbol(f"tip4_{i}") in used:
                raise RuntimeError("a kernel needs phi'''' at the tip; extend the tip array")
        return lines

    # ------------------------------------------------------------------ kernels
    def kernel_source(self, name):
        """Source text of one kernel function."""
        S = self.S
        labels = [lab for lab, _ in self.kernels[name]]
        exprs = [self._tipify(e) for _, e in self.kernels[name]]
        integrals = list(sp.ordered(set().union(*[e.atoms(sp.Integral) for e in exprs])))
        acc = {I: sp.Symbol(f"I{k}") for k, I in enumerate(integrals)}
        exprs = [e.xreplace(acc) for e in exprs]
        integrands = []
        for I in integrals:
            (var, lo, hi), = I.limits
            assert var == S.eta and lo == 0 and hi == S.eA, I.limits
            f = I.function.xreplace(self.node_syms)
            if f.atoms(sp.Function) - {a for a in f.atoms(sp.Function) if a.func in (sp.sin, sp.cos)}:
                raise RuntimeError(f"unresolved function in integrand: {f}")
            integrands.append(f)

        body = []
        outer_repl, outer_red = sp.cse(exprs, symbols=sp.numbered_symbols("c"), order="canonical")
        node_repl, node_red = (sp.cse(integrands, symbols=sp.numbered_symbols("n"), order="canonical")
                               if integrands else ([], []))
        used = set()
        for _, e in outer_repl:
            used |= e.free_symbols
        for e in outer_red:
            used |= e.free_symbols
        for _, e in node_repl:
            used |= e.free_symbols
        for e in node_red:
            used |= e.free_symbols
        body += self._unpack(used)
        if integrals:
            for k in range(len(integrals)):
                body.append(f"I{k} = 0.0")
            body.append("for k in range(eta.shape[0]):")
            loop = []
            if S.eta in used:
                loop.append("eta_k = eta[k]")
            for i in range(S.n):
                for d in range(4):
                    if sp.Symbol(f"b{d}_{i}") in used:
                        if d == 3:
                            raise RuntimeError("an integrand needs phi''' at the nodes")
                        loop.append(f"b{d}_{i} = B[{d}, k, {i}]")
            loop.append("w_k = wts[k]")
            sub = {S.eta: sp.Symbol("eta_k")}
            for s_, e in node_repl:
                loop.append(f"{s_} = {self._p(e.xreplace(sub))}")
            for k, e in enumerate(node_red):
                loop.append(f"I{k} += w_k*({self._p(e.xreplace(sub))})")
            body += ["    " + ln for ln in loop]
        for s_, e in outer_repl:
            body.append(f"{s_} = {self._p(e)}")
        for j, e in enumerate(outer_red):
            body.append(f"out[{j}] = {self._p(e)}  # {labels[j]}")
        doc = (f'    """Kernel {name!r} of scene {self.scene.name}: out[0:{len(labels)}] = '
               f'{", ".join(labels[:6])}{", ..." if len(labels) > 6 else ""}."""')
        src = ["@njit(cache=True)",
               f"def {name}(x, xd, par, eta, wts, B, tip, out):", doc]
        src += ["    " + ln for ln in body]
        return "\n".join(src) + "\n"

    def module_source(self, header):
        """The whole module: header, imports, metadata and every kernel."""
        sc = self.scene
        parts = [header.rstrip("\n"), "",
                 "from math import cos, sin, sqrt", "", "from numba import njit", ""]
        parts.append(f"SCENE = {{'name': {sc.name!r}, 'modes': {sc.modes}, 'hub': {sc.hub!r}, "
                     f"'beam_gravity': {sc.beam_gravity!r}}}")
        parts.append(f"PARAMS = {tuple(PARAMS)!r}")
        parts.append(f"COORDINATES = {tuple(str(v) for v in self.x)!r}")
        outs = {k: tuple(lab for lab, _ in v) for k, v in self.kernels.items()}
        parts.append("OUTPUTS = {")
        for k, v in outs.items():
            parts.append(f"    {k!r}: {v!r},")
        parts.append("}")
        parts.append("")
        for name in self.kernels:
            parts.append("")
            parts.append(self.kernel_source(name))
        parts.append("")
        parts.append("KERNELS = {" + ", ".join(f"{k!r}: {k}" for k in self.kernels) + "}")
        return "\n".join(parts) + "\n"
