"""The plugin class: thin hooks that dispatch by fully qualified name to the table.

Every hook is guarded: an unexpected exception becomes a ``geo-plugin``
diagnostic at the call and the default type, never a mypy crash.
"""

from __future__ import annotations

import functools
import traceback
from collections.abc import Callable
from typing import Any, TypeVar

from mypy.nodes import TypeInfo, Var
from mypy.options import Options
from mypy.plugin import (
    AnalyzeTypeContext,
    AttributeContext,
    ClassDefContext,
    FunctionContext,
    FunctionSigContext,
    MethodContext,
    MethodSigContext,
    Plugin,
    ReportConfigContext,
)
from mypy.types import (
    CallableType,
    FunctionLike,
    Instance,
    Overloaded,
    Type,
    TypeType,
    get_proper_type,
)

from geotypes.rules import OPERATIONS, RELATIONS, TABLE_HASH, Operation, Relation
from geotypes_mypy import _config
from geotypes_mypy._annotations import analyzed
from geotypes_mypy._codes import PLUGIN
from geotypes_mypy._construct import (
    constructed,
    loosen_constructor,
    loosen_constructor_method,
)
from geotypes_mypy._frames import FRAME, built_of, frame_constructed, loosen_frame, loosen_of
from geotypes_mypy._functions import HookContext, UserFunctions
from geotypes_mypy._graph import graph_query, graph_query_signature
from geotypes_mypy._operations import (
    ARRAY_OPERATORS,
    PACKAGE,
    REFLECTED,
    array_on_the_left,
    class_reference_any_expr,
    loosen_class_attribute,
    loosen_function_signature,
    loosen_signature,
    operation_result,
    super_call,
)
from geotypes_mypy._partial import PARTIAL, partial_hook
from geotypes_mypy._robots import graph_method, reader_hook, robot_hook
from geotypes_mypy._stored import is_super_call, stored_operation
from geotypes_mypy._variance import covariant_names

__version__ = "0.1.0"

_Ctx = TypeVar("_Ctx", bound=HookContext)
_R = TypeVar("_R")

_RELATION_FULLNAMES = frozenset(f"{PACKAGE}.{name}" for name in RELATIONS)

#: Class methods that construct a relation from names (not operations of the table).
CONSTRUCTOR_METHODS = frozenset(
    {"from_rotation_translation"}
    | {
        f"from_{rep}{suffix}"
        for rep in (
            "quaternion_wxyz",
            "quaternion_xyzw",
            "euler",
            "rpy",
            "axis_angle",
            "rotation_vector",
            "scipy",
        )
        for suffix in ("", "_translation")
    }
)


def _guarded(
    hook: Callable[[_Ctx], _R], fallback: Callable[[_Ctx], _R], what: str
) -> Callable[[_Ctx], _R]:
    """Run ``hook``; on any exception report ``geo-plugin`` and return the fallback."""

    @functools.wraps(hook)
    def run(ctx: _Ctx) -> _R:
        try:
            return hook(ctx)
        except Exception as error:
            where = traceback.extract_tb(error.__traceback__)[-1]
            ctx.api.fail(
                f"geotypes plugin: internal error while checking {what} "
                f"({type(error).__name__}: {error} at {where.name}:{where.lineno}); "
                "this call was not checked, please report it",
                ctx.context,
                code=PLUGIN,
            )
            return fallback(ctx)

    return run


def _default_return(ctx: FunctionContext | MethodContext) -> Type:
    return ctx.default_return_type


def _default_signature(ctx: MethodSigContext) -> CallableType:
    return ctx.default_signature


def _default_function_signature(ctx: FunctionSigContext) -> FunctionLike:
    return ctx.default_signature


def _class_reference(relation: Relation, ctx: AttributeContext) -> Type:
    """``PoseCoord.from_rotation_translation``: the class reference is no ``Any``
    expression, and the call one signature (see ``_construct.loosen_constructor_method``)."""
    class_reference_any_expr(ctx.api, ctx.context)
    return loosen_constructor_method(relation, ctx)


def _frames_reference(relation: str, ctx: AttributeContext) -> Type:
    """``PoseCoord.of``: no ``Any`` expression, and the call one loose signature."""
    class_reference_any_expr(ctx.api, ctx.context)
    return loosen_of(relation, ctx)


def _default_attribute(ctx: AttributeContext) -> Type:
    return ctx.default_attr_type


def _returns_ours(ctx: MethodContext, relation: str) -> bool:
    """The call returns a geotypes relation, or is made on a class deriving from
    ``relation`` (guards the short ``name of Class`` form, which names the class
    without its module; ``TwistCoord.power(t, w)`` returns a float)."""
    default = get_proper_type(ctx.default_return_type)
    if isinstance(default, Instance) and default.type.module_name == PACKAGE:
        return True
    owner = get_proper_type(ctx.type)
    info: TypeInfo | None = None
    if isinstance(owner, FunctionLike) and owner.is_type_obj():
        info = owner.type_object()
    elif isinstance(owner, TypeType) and isinstance(owner.item, Instance):
        info = owner.item.type
    target = f"{PACKAGE}.{relation}"
    return info is not None and any(base.fullname == target for base in info.mro)


#: numpy's array operators the plugin types when a relation is the other operand.
ARRAY_METHODS = frozenset(ARRAY_OPERATORS) | frozenset(REFLECTED)

#: The operators of the table (``__add__``, ...): ``a + b`` reaches the method hooks.
OPERATORS = frozenset(op.name for op in OPERATIONS.values() if op.is_operator)


class GeotypesPlugin(Plugin):
    """Checks geotypes operations; see ``geotypes.rules`` for what is checked."""

    def _relation_of(self, class_fullname: str) -> str | None:
        """The geotypes relation a class is or derives from, by fully qualified name."""
        module, _, name = class_fullname.rpartition(".")
        if module == PACKAGE and name in RELATIONS:
            return name
        if module in ("builtins", "typing", "typing_extensions", "numpy") or not module:
            return None
        try:
            node = self.lookup_fully_qualified(class_fullname)
        except (KeyError, AssertionError):
            return None
        info = node.node if node is not None else None
        if not isinstance(info, TypeInfo):
            return None
        for base in info.mro[1:]:
            base_module, _, base_name = base.fullname.rpartition(".")
            if base_module == PACKAGE and base_name in RELATIONS:
                return base_name
        return None

    def _operation(self, fullname: str) -> Operation | None:
        """The table's operation a method is, cached (but under the daemon, whose
        edits may change a class's bases): mypy asks at every method call."""
        if fullname in self._operations:
            return self._operations[fullname]
        op = self._find_operation(fullname)
        if not self.user_functions.revalidate:
            self._operations[fullname] = op
        return op

    def _find_operation(self, fullname: str) -> Operation | None:
        class_fullname, _, method = fullname.rpartition(".")
        if method.startswith("__") and method not in OPERATORS:
            return None
        relation = self._relation_of(class_fullname)
        if relation is None:
            return None
        return OPERATIONS.get((relation, method))

    def _constructed_relation(self, fullname: str) -> str | None:
        """The relation a call of ``fullname`` constructs: the class or a user's subclass."""
        module, _, name = fullname.rpartition(".")
        if module == PACKAGE:
            return name if name in RELATIONS else None
        return self._relation_of(fullname)

    def _super_operation(self, fullname: str) -> Operation | None:
        """``super().method(...)``: mypy names the callee "method of Class", as a function."""
        method, _, relation = fullname.partition(" of ")
        return OPERATIONS.get((relation, method)) if relation in RELATIONS else None

    def get_function_hook(self, fullname: str) -> Callable[[FunctionContext], Type] | None:
        if " of " in fullname:  # super().method(...), or a stored operation not named
            op = self._super_operation(fullname)
            if op is None:
                return None
            return _guarded(functools.partial(self._of_call, op), _default_return, op.label)
        if fullname == FRAME:
            return _guarded(frame_constructed, _default_return, "Frame(...)")
        if fullname == PARTIAL:
            hook = partial_hook()
            return _guarded(hook, _default_return, "functools.partial") if hook else None
        relation = self._constructed_relation(fullname)
        if relation is None:
            hook = self.user_functions.result_hook(fullname)
            reader = reader_hook(fullname, hook)  # ROS readers: frames and names mixed
            if reader is not None:
                return _guarded(reader, _default_return, fullname.rpartition(".")[2])
            if hook is None and self._is_variable(fullname):  # maybe a stored operation
                return self._stored_hook
            return hook
        return _guarded(_constructor(RELATIONS[relation]), _default_return, f"{relation}(...)")

    def _of_call(self, op: Operation, ctx: FunctionContext) -> Type:
        if is_super_call(ctx):
            return super_call(op, ctx)
        return stored_operation(self._operation, self._stored_constructor, ctx)

    def _stored_constructor(self, fullname: str) -> Callable[[FunctionContext], Type] | None:
        """The constructor check of a relation's class method read into a variable."""
        class_fullname, _, method = fullname.rpartition(".")
        if method not in CONSTRUCTOR_METHODS:
            return None
        relation = self._relation_of(class_fullname)
        return _constructor(RELATIONS[relation]) if relation is not None else None

    def _is_variable(self, fullname: str) -> bool:
        """A local name, or a module's variable: a call of it may be a stored operation."""
        known = self._variables.get(fullname)
        if known is not None and not self.user_functions.revalidate:
            return known
        if "." not in fullname:
            found = True
        else:
            try:
                node = self.lookup_fully_qualified(fullname)
            except (KeyError, AssertionError):
                node = None
            found = node is not None and isinstance(node.node, Var)
        self._variables[fullname] = found
        return found

    def get_type_analyze_hook(self, fullname: str) -> Callable[[AnalyzeTypeContext], Type] | None:
        """A relation annotation: its ``str`` slots are unknown names (see _annotations)."""
        if fullname not in _RELATION_FULLNAMES or self._analyzing:  # asked for every type
            return None
        return _guarded(
            functools.partial(analyzed, self._default_analysis),
            self._default_analysis,
            f"the annotation {fullname.rpartition('.')[2]}[...]",
        )

    def _default_analysis(self, ctx: AnalyzeTypeContext) -> Type:
        """mypy's own analysis of the annotation (this plugin's hook stands aside)."""
        self._analyzing = True
        try:
            return ctx.api.analyze_type(ctx.type)
        finally:
            self._analyzing = False

    def get_function_signature_hook(
        self, fullname: str
    ) -> Callable[[FunctionSigContext], FunctionLike] | None:
        if " of " in fullname:
            op = self._super_operation(fullname)
            if op is None:
                return None
            return _guarded(
                functools.partial(loosen_function_signature, op),
                _default_function_signature,
                op.label,
            )
        if fullname == FRAME:
            return _guarded(loosen_frame, _default_function_signature, "Frame(...)")
        relation = self._constructed_relation(fullname)
        if relation is None:  # a user's function or class: see ``_functions``
            return self.user_functions.signature_hook(fullname)
        return _guarded(
            functools.partial(loosen_constructor, RELATIONS[relation]),
            _default_function_signature,
            f"{relation}(...)",
        )

    def get_method_signature_hook(
        self, fullname: str
    ) -> Callable[[MethodSigContext], CallableType] | None:
        fullname = graph_method(fullname)  # a robot graph's queries are the graph's
        query = graph_query_signature(fullname)
        if query is not None:  # RelationGraph.pose(frame, ref) and the other queries
            return _guarded(query, _default_signature, fullname.rpartition(".")[2])
        op = self._operation(fullname)
        if op is None:
            return self.user_functions.signature_hook(fullname)
        return _guarded(functools.partial(loosen_signature, op), _default_signature, op.label)

    def get_class_attribute_hook(self, fullname: str) -> Callable[[AttributeContext], Type] | None:
        """A method read from the class (a class method, or an unbound call)."""
        op = self._operation(fullname)
        if op is None:
            class_fullname, _, method = fullname.rpartition(".")
            relation = self._relation_of(class_fullname)
            if method == "of" and relation is not None:
                return _guarded(
                    functools.partial(_frames_reference, relation), _default_attribute, fullname
                )
            if method in CONSTRUCTOR_METHODS and relation is not None:
                return _guarded(
                    functools.partial(_class_reference, RELATIONS[relation]),
                    _default_attribute,
                    fullname,
                )
            return None
        return _guarded(functools.partial(loosen_class_attribute, op), _default_attribute, op.label)

    def get_method_hook(self, fullname: str) -> Callable[[MethodContext], Type] | None:
        hook = self._method_hook(graph_method(fullname))
        robot = robot_hook(fullname, hook)  # typed robots: links checked first (_robots)
        if robot is not None:
            return _guarded(robot, _default_return, fullname.rpartition(".")[2])
        return hook

    def _method_hook(self, fullname: str) -> Callable[[MethodContext], Type] | None:
        if " of " in fullname:  # a class method called on its class: "method of Class"
            return self._class_method_hook(*fullname.split(" of ", 1))
        query = graph_query(fullname)
        if query is not None:  # RelationGraph.pose(...) and the other queries
            return _guarded(query, _default_return, fullname.rpartition(".")[2])
        if fullname.startswith("numpy.ndarray.") and fullname[14:] in ARRAY_METHODS:
            method = fullname[14:]
            return _guarded(
                functools.partial(array_on_the_left, method), _default_return, f"array {method}"
            )
        op = self._operation(fullname)
        if op is not None:
            return _guarded(functools.partial(operation_result, op), _default_return, op.label)
        class_fullname, _, method = fullname.rpartition(".")
        if method == "of":
            relation = self._relation_of(class_fullname)
            if relation is not None:
                return _guarded(
                    functools.partial(built_of, relation), _default_return, f"{relation}.of"
                )
        if method in CONSTRUCTOR_METHODS:
            relation = self._relation_of(class_fullname)
            if relation is not None:
                return _guarded(
                    _constructor(RELATIONS[relation]), _default_return, f"{relation}.{method}"
                )
        stored = self._class_attribute(fullname)
        if stored is not None:  # class Ops: compose = PositionCoord.compose; Ops.compose(a, b)
            return stored
        return self.user_functions.result_hook(fullname)

    def _class_attribute(self, fullname: str) -> Callable[[MethodContext], Type] | None:
        """The hook of a call of a user class's attribute that holds an operation."""
        class_fullname, _, name = fullname.rpartition(".")
        known = self._attributes.get(fullname)
        if known is not None and not self.user_functions.revalidate:
            return self._stored_method_hook if known else None
        try:
            node = self.lookup_fully_qualified(class_fullname) if class_fullname else None
        except (KeyError, AssertionError):
            node = None
        info = node.node if node is not None else None
        symbol = info.names.get(name) if isinstance(info, TypeInfo) else None
        found = (
            symbol is not None
            and isinstance(symbol.node, Var)
            and isinstance(get_proper_type(symbol.node.type), (CallableType, Overloaded))
        )
        self._attributes[fullname] = found
        return self._stored_method_hook if found else None

    def _class_attribute_call(self, ctx: MethodContext) -> Type:
        """``Ops.compose(a, b)`` read from the class: the stored operation's check. Read
        from an instance, Python binds the instance as the subject: mypy's error stands."""
        receiver = get_proper_type(ctx.type)
        if not (
            isinstance(receiver, TypeType)
            or (isinstance(receiver, FunctionLike) and receiver.is_type_obj())
        ):
            return ctx.default_return_type
        return stored_operation(self._operation, self._stored_constructor, ctx)

    def _class_method_hook(
        self, method: str, relation: str
    ) -> Callable[[MethodContext], Type] | None:
        if relation not in RELATIONS:
            return None
        op = OPERATIONS.get((relation, method))
        if op is not None:
            check: Callable[[MethodContext], Type] = functools.partial(operation_result, op)
        elif method == "of":
            check = functools.partial(built_of, relation)
        elif method in CONSTRUCTOR_METHODS:
            check = _constructor(RELATIONS[relation])
        else:
            return None

        def hook(ctx: MethodContext) -> Type:
            if not _returns_ours(ctx, relation):
                return ctx.default_return_type
            class_reference_any_expr(ctx.api, ctx.context)
            return check(ctx)

        return _guarded(hook, _default_return, f"{relation}.{method}")

    def __init__(self, options: Options) -> None:
        super().__init__(options)
        self._analyzing = False  # inside mypy's own analysis of a relation annotation
        # [tool.geotypes] beside mypy's configuration (see _config); exits if invalid.
        self.settings = _config.load_or_exit(options.config_file)
        self._config_data = {
            "geotypes_rules": TABLE_HASH,
            "geotypes_mypy": __version__,
            "geotypes_settings": self.settings.as_data(),
        }
        self.user_functions = UserFunctions(self, options, _guarded)
        self._operations: dict[str, Operation | None] = {}
        self._variables: dict[str, bool] = {}
        self._attributes: dict[str, bool] = {}  # a user class's attribute holds a callable
        self._stored_hook = _guarded(
            functools.partial(stored_operation, self._operation, self._stored_constructor),
            _default_return,
            "a stored operation",
        )
        self._stored_method_hook = _guarded(
            self._class_attribute_call,
            _default_return,
            "an operation stored as a class attribute",
        )

    def get_customize_class_mro_hook(
        self, fullname: str
    ) -> Callable[[ClassDefContext], None] | None:
        """The relation classes' names are covariant for mypy (see ``_variance``)."""
        if fullname not in _RELATION_FULLNAMES and fullname != FRAME:
            return None
        return covariant_names

    def report_config_data(self, ctx: ReportConfigContext) -> Any:
        """The table's fingerprint and the settings: editing either invalidates mypy's cache.

        mypy asks once per module (stubs included): the answer is built once, in ``__init__``.
        """
        return self._config_data


def _constructor(relation: Relation) -> Callable[[FunctionContext | MethodContext], Type]:
    return functools.partial(constructed, relation)


# ------------------------------------------------------------ remembered look-ups
# mypy asks for a hook at every call site (about 70,000 times on a 20,000-line
# project), and each answer above builds a guarded closure. Where the answer
# follows from the name and the table alone (geotypes' own classes, the modules
# that hold none, "method of Class"), it is remembered: for the whole run, and
# across a daemon's runs (editing the table or the plugin restarts the daemon).
# A user's class or function is looked up every time under the daemon only (an edit
# can change its bases or its signature); in a single run every answer is remembered.

_FIXED_MODULES = (f"{PACKAGE}.", "builtins.", "typing.", "typing_extensions.", "numpy.")


def _fixed(fullname: str) -> bool:
    return fullname.startswith(_FIXED_MODULES) or " of " in fullname


def _remembering(find: Callable[[GeotypesPlugin, str], _R]) -> Callable[[GeotypesPlugin, str], _R]:
    memo = f"_hooks_{find.__name__}"  # one dict per kind of hook: a plain str key

    @functools.wraps(find)
    def look_up(self: GeotypesPlugin, fullname: str) -> _R:
        hooks: dict[str, Any] | None = self.__dict__.get(memo)
        if hooks is None:
            hooks = self.__dict__[memo] = {}
        elif fullname in hooks:
            return hooks[fullname]  # type: ignore[no-any-return]
        hook = find(self, fullname)
        if _fixed(fullname) or not self.user_functions.revalidate:  # (not the daemon)
            hooks[fullname] = hook
        return hook

    return look_up


for _name in (
    "get_function_hook",
    "get_function_signature_hook",
    "get_method_signature_hook",
    "get_class_attribute_hook",
    "get_method_hook",
):
    setattr(GeotypesPlugin, _name, _remembering(getattr(GeotypesPlugin, _name)))
