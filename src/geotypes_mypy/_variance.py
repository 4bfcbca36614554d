"""For mypy, the names of a relation are covariant type parameters.

The stubs declare them invariant, which is what a checker without this plugin
needs: there, an operation's signature alone must refuse ``b.compose(a)``, and
only invariant type variables make it do so. With the plugin every operation
and every annotated user function is checked slot by slot by the plugin itself,
and invariance only gets in the way where mypy *joins* two relations of
different names: ``[a_b, b_c]``, ``{"x": a_b, "y": b_c}``, ``max(a_b, b_c)``.
mypy joins two instances of one invariant generic class with different
arguments to ``object`` (``"object" has no attribute "inverse"``), and no hook
reaches a join. Covariant names join slot by slot instead: equal names stay,
different ones become ``str``, unknown names, which geo-unchecked reports.

Covariance is also sound for names: a relation whose point is ``"a"`` is a
relation whose point is ``Literal["a", "b"]``, or some ``str``.

The variance is set on the class's own type variables while mypy analyses the
stub (a class-MRO hook, which runs once per class, before any use of it), so
mypy's cache of the stub records it; the stub on disk, and so pyright and mypy
without the plugin, keep invariant names.
"""

from __future__ import annotations

from mypy.nodes import COVARIANT
from mypy.plugin import ClassDefContext
from mypy.types import TypeVarType

from geotypes_mypy._codes import PLUGIN


def covariant_names(ctx: ClassDefContext) -> None:
    """Make the type variables of a relation class covariant (for this mypy run)."""
    try:
        for variable in ctx.cls.info.defn.type_vars:
            if isinstance(variable, TypeVarType):
                variable.variance = COVARIANT
    except Exception as error:  # never crash mypy: the names stay invariant
        ctx.api.fail(
            f"geotypes plugin: internal error while preparing {ctx.cls.name} "
            f"({type(error).__name__}: {error}); its names stay invariant, so a list of "
            "relations with different names joins to object; please report it",
            ctx.cls,
            code=PLUGIN,
        )
