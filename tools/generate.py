"""Write the typed interface and the reference tables from the rules table.

``python tools/generate.py`` writes ``stubs/geotypes-stubs/__init__.pyi``,
``stubs/geotypes-stubs/py.typed`` and the generated sections of ``docs/reference.md``
(the relations, the operations, the error codes; the README links to it);
``python tools/generate.py --check`` writes nothing and exits 1 if any of them
is out of date. Everything is derived from ``geotypes.rules``: no constraint is
restated here.
"""

from __future__ import annotations

import argparse
import inspect
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))

from geotypes import _errors, rules  # noqa: E402  (needs the sys.path line above)
from geotypes._conventions import EULER_AXES, EULER_KINDS  # noqa: E402
from geotypes._relations import REPRESENTATIONS, Representation  # noqa: E402
from geotypes.graph._plan import KINDS  # noqa: E402

STUB_DIR = ROOT / "stubs" / "geotypes-stubs"
STUB = STUB_DIR / "__init__.pyi"
PY_TYPED = STUB_DIR / "py.typed"
REFERENCE = ROOT / "docs" / "reference.md"
TIME_GUIDE = ROOT / "docs" / "time-guide.md"
README = ROOT / "README.md"

#: Extra constructors (class methods taking names then arrays), per class.
ALT_CONSTRUCTORS: dict[str, tuple[str, tuple[str, ...]]] = {
    "PoseCoord": ("from_rotation_translation", ("rotation", "translation")),
}

#: The stub types of the keyword-only convention arguments of representations.
CONVENTION_TYPES = {"axes": "_EulerAxes", "kind": "_EulerKind"}
#: Classes with rotation representations, and the suffix of their method names.
REPRESENTED = {"OrientationCoord": "", "PoseCoord": "_translation"}
ARRAY = "NDArray[np.float64]"

Ref = tuple[str, str]


def camel(text: str) -> str:
    """``ref_point`` -> ``RefPoint``."""
    return "".join(part.capitalize() for part in text.split("_"))


def class_var(slot: str) -> str:
    """The class TypeVar of a slot."""
    return f"_{camel(slot)}"


def literal_var(slot: str) -> str:
    """The LiteralString-bound TypeVar of a slot, used by constructors."""
    return f"_Lit{camel(slot)}"


# --------------------------------------------------------------------------
# Union-find over (operand, slot) pairs.
# --------------------------------------------------------------------------


class UnionFind:
    """Groups of (operand, slot) pairs that constraints make equal."""

    def __init__(self, items: Iterable[Ref]) -> None:
        self.parent: dict[Ref, Ref] = {item: item for item in items}

    def find(self, item: Ref) -> Ref:
        root = item
        while self.parent[root] != root:
            root = self.parent[root]
        self.parent[item] = root
        return root

    def union(self, a: Ref, b: Ref) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[rb] = ra

    def groups(self) -> list[list[Ref]]:
        """The groups, each in item order, ordered by their first item."""
        by_root: dict[Ref, list[Ref]] = {}
        for item in self.parent:
            by_root.setdefault(self.find(item), []).append(item)
        return list(by_root.values())


def operation_refs(op: rules.Operation) -> list[Ref]:
    """Every (operand, slot) pair of an operation, subject first, in slot order."""
    return [
        (operand, slot)
        for operand in op.operands
        for slot in rules.RELATIONS[op.operand_kind(operand)].slots
    ]


def operation_groups(
    op: rules.Operation, *, pinned: bool = False, form: rules.Form | None = None
) -> UnionFind:
    """The union-find of an operation's constraints (and, if asked, every operand's pin,
    and the constraints of one of its forms)."""
    uf = UnionFind(operation_refs(op))
    for constraint in op.constraints + (form.constraints if form is not None else ()):
        uf.union(constraint.given, constraint.expected)
    if pinned:
        for operand in op.operands:
            pin = rules.RELATIONS[op.operand_kind(operand)].pinned
            if pin is not None:
                uf.union((operand, pin[0]), (operand, pin[1]))
    return uf


def operation_typevars(op: rules.Operation, form: rules.Form | None = None) -> dict[Ref, str]:
    """The TypeVar of every (operand, slot): the subject's class TypeVar or a fresh one."""
    uf = operation_groups(op, form=form)
    names: dict[Ref, str] = {}
    for group in uf.groups():
        subject = [slot for operand, slot in group if operand == "self"]
        if len(subject) > 1:
            raise ValueError(f"{op.label}: constraints equate subject slots {subject}")
        if subject:
            name = class_var(subject[0])
        else:
            operand, slot = group[0]
            name = f"_{camel(operand)}{camel(slot)}"
        for ref in group:
            names[ref] = name
    return names


def table_errors() -> list[str]:
    """Inconsistencies of the rules table that would make the stub wrong."""
    errors = []
    for op in rules.OPERATIONS.values():
        refs = [ref for c in op.constraints for ref in (c.given, c.expected)]
        for form in op.forms:
            refs += [ref for c in form.constraints for ref in (c.given, c.expected)]
        refs += list(op.result.slots)
        names = {p.name for p in op.name_params}
        for param in op.params:
            if param.kind not in rules.RELATIONS and param.kind not in rules.VALUE_KINDS:
                errors.append(f"{op.label}: unknown parameter kind {param.kind!r}")
        for name in names - set(rules.SLOT_LABELS):
            errors.append(f"{op.label}: the name parameter {name!r} is not named after a slot")
        for operand, slot in refs:
            if slot == rules.NAME:
                if operand not in names:
                    errors.append(f"{op.label}: {operand!r} is not a name parameter")
                continue
            if slot not in rules.RELATIONS[op.operand_kind(operand)].slots:
                errors.append(f"{op.label}: {operand!r} has no slot {slot!r}")
        if op.result.kind != "float":
            want = len(rules.RELATIONS[op.result.kind].slots)
            if len(op.result.slots) != want:
                errors.append(
                    f"{op.label}: the result {op.result.kind} has {want} slots, "
                    f"the table gives {len(op.result.slots)}"
                )
    return errors


# --------------------------------------------------------------------------
# The stub.
# --------------------------------------------------------------------------


def generic(kind: str, args: Sequence[str]) -> str:
    return f"{kind}[{', '.join(args)}]"


def relation_type(kind: str, operand: str, names: dict[Ref, str]) -> str:
    return generic(kind, [names[(operand, slot)] for slot in rules.RELATIONS[kind].slots])


def result_type(op: rules.Operation, names: dict[Ref, str]) -> str:
    if op.result.kind == "float":
        return "float"
    return generic(op.result.kind, [names[ref] for ref in op.result.slots])


def docstring(text: str, indent: str) -> list[str]:
    return [f'{indent}"""{text}"""']


def stub_operation(op: rules.Operation) -> list[str]:
    """One operation as a method (or class method) of its owner.

    With name parameters, two overloads as for constructors: a literal name (a
    LiteralString TypeVar, so that pyright keeps it too) fills its result slot;
    a plain ``str`` gives ``Any`` there. With forms, one overload per form.
    """
    lines: list[str] = []
    if op.forms:  # one overload per form: a checker without the plugin picks the form
        for form in op.forms:
            lines += _stub_signature(op, operation_typevars(op, form), ["    @overload"])
        return lines
    names = operation_typevars(op)
    if not op.name_params:
        return _stub_signature(op, names, [])
    for variant in ("literal", "str"):
        for param in op.name_params:
            names[(param.name, rules.NAME)] = (
                literal_var(param.name) if variant == "literal" else "Any"
            )
        lines += _stub_signature(op, names, ["    @overload"])
        if variant == "str":
            # mypy reads LiteralString as str, so to it the fallback is unreachable.
            lines[-2] += "  # type: ignore[overload-cannot-match]"
    return lines


def _stub_param(op: rules.Operation, param: rules.Param, names: dict[Ref, str]) -> str:
    if param.is_relation:
        return f"{param.name}: {relation_type(param.kind, param.name, names)}"
    if param.kind == "float":
        return f"{param.name}: float"
    if param.kind == "scalar":
        return f"{param.name}: _Factor"
    if param.is_name:
        typ = names[(param.name, rules.NAME)]
        return f"{param.name}: {'str' if typ == 'Any' else typ}"
    raise ValueError(f"{op.label}: unknown parameter kind {param.kind!r}")


def _stub_signature(op: rules.Operation, names: dict[Ref, str], decorators: list[str]) -> list[str]:
    params = ["cls" if op.classmethod else "self"]
    params += [_stub_param(op, param, names) for param in op.params]
    lines = list(decorators) + (["    @classmethod"] if op.classmethod else [])
    lines.append(f"    def {op.name}({', '.join(params)}) -> {result_type(op, names)}:")
    lines += docstring(op.doc, "        ")
    return lines


def constructor_overloads(
    relation: rules.Relation, name: str, arrays: Sequence[str], *, classmethod: bool
) -> list[str]:
    """The two overloads of a constructor: literal names first, then plain ``str``."""
    pin = dict([relation.pinned]) if relation.pinned else {}
    literal = {slot: literal_var(pin.get(slot, slot)) for slot in relation.slots}
    first = "cls" if classmethod else "self"
    out: list[str] = []
    for variant in ("literal", "str"):
        params: list[str] = []
        if variant == "literal":
            args = [literal[slot] for slot in relation.slots]
            params += [f"{slot}: {literal[slot]}" for slot in relation.slots]
        else:
            # Any, not str, in every slot: a relation built from a name only known at
            # run time must still combine with literal-named ones under pyright
            # (invariant parameters would reject Literal['e'] against str).
            args = ["Any"] * len(relation.slots)
            params += [f"{slot}: str" for slot in relation.slots]
        params += arrays
        own = generic(relation.name, args)
        if classmethod:
            out += ["    @overload", "    @classmethod"]
            sig = f"    def {name}({first}, {', '.join(params)}) -> {own}: ..."
        else:
            out.append("    @overload")
            sig = f"    def {name}(self: {own}, {', '.join(params)}) -> None: ..."
        if classmethod and variant == "literal":
            # The literal result is narrower than the str one, which pyright flags.
            sig += "  # pyright: ignore[reportOverlappingOverload]"
        if variant == "str":
            # mypy reads LiteralString as str, so to it the fallback is unreachable.
            sig += "  # type: ignore[overload-cannot-match]"
        out.append(sig)
    return out


def constructor_arrays(relation: rules.Relation) -> list[str]:
    if not relation.coordinate:
        return []
    if relation.components:
        return [
            "numbers: ArrayLike | None = None",
            "*",
            *(f"{part}: ArrayLike | None = None" for part in relation.components),
        ]
    return ["numbers: ArrayLike"]


def stub_relation(relation: rules.Relation) -> list[str]:
    """One relation class."""
    lines = [f"class {relation.name}(Generic[{', '.join(class_var(s) for s in relation.slots)}]):"]
    summary = relation.summary
    if relation.coordinate:
        summary += f"; numbers {relation.shape}: {relation.numbers}"
    if relation.pinned:
        summary += f" ({relation.pinned[0]} = {relation.pinned[1]})"
    lines += docstring(summary[0].upper() + summary[1:] + ".", "    ")
    lines += constructor_overloads(
        relation, "__init__", constructor_arrays(relation), classmethod=False
    )
    if relation.name in ALT_CONSTRUCTORS:
        name, arrays = ALT_CONSTRUCTORS[relation.name]
        lines += constructor_overloads(
            relation, name, [f"{a}: ArrayLike" for a in arrays], classmethod=True
        )
    lines += stub_of(relation)
    if relation.name in REPRESENTED:
        lines += stub_representations(relation, REPRESENTED[relation.name])
    for slot in relation.slots:
        lines += ["    @property", f"    def {slot}(self) -> {class_var(slot)}: ..."]
    names = ", ".join(class_var(s) for s in relation.slots)
    lines += ["    @property", f"    def names(self) -> tuple[{names}]: ..."]
    if relation.coordinate:
        lines.append(
            "    def __array__(self, dtype: DTypeLike | None = None, copy: bool | None = None)"
            " -> NDArray[np.float64]: ..."
        )
        lines += stub_batch(relation)
    for op in rules.operations_of(relation.name):
        lines += stub_operation(op)
    return lines


def stub_batch(relation: rules.Relation) -> list[str]:
    """Batches: the same class (same type parameters) whatever the leading axes."""
    own = generic(relation.name, [class_var(s) for s in relation.slots])
    anyone = generic(relation.name, ["Any"] * len(relation.slots))
    return [
        "    @property",
        "    def batch_shape(self) -> tuple[int, ...]:",
        '        """The leading axes of the numbers: () for a single relation, (N,) for N."""',
        "    def __len__(self) -> int:",
        '        """The length of the first batch axis; TypeError for a single relation."""',
        "    def __bool__(self) -> bool: ...",
        "    def __getitem__(self, index: Any) -> " + own + ":",
        '        """An element or a sub-batch, with the same names."""',
        "    def __iter__(self) -> Iterator[" + own + "]:",
        '        """The elements along the first batch axis, with the same names."""',
        f"    def isclose(self, other: {anyone}, *, rtol: float = ..., atol: float = ...) -> bool:",
        '        """Same class and names, numbers within a tolerance (an array for batches)."""',
        f"    def allclose(self, other: {anyone}, *, rtol: float = ..., atol: float = ...)"
        " -> bool:",
        '        """isclose for every relation of the batches: one bool."""',
    ]


def _reader_type(rep: Representation, suffix: str) -> str:
    own = [rep.foreign or ARRAY] * len(rep.params)
    parts = [*own, ARRAY] if suffix else own
    return parts[0] if len(parts) == 1 else f"tuple[{', '.join(parts)}]"


def stub_representations(relation: rules.Relation, suffix: str) -> list[str]:
    """``from_<name>`` constructors and ``as_<name>`` readers of every representation."""
    own = generic(relation.name, [class_var(s) for s in relation.slots])
    lines: list[str] = []
    for rep in REPRESENTATIONS:
        arrays = [f"{param}: {rep.foreign or 'ArrayLike'}" for param, _ in rep.params]
        if suffix:
            arrays.append("translation: ArrayLike")
        conventions = [f"{c}: {CONVENTION_TYPES[c]}" for c in rep.conventions]
        if conventions:
            arrays += ["*", *conventions]
        lines += constructor_overloads(
            relation, f"from_{rep.name}{suffix}", arrays, classmethod=True
        )
    if suffix:
        lines += [
            f"    def as_matrix(self) -> {ARRAY}:",
            '        """The homogeneous transform [R p; 0 1], (..., 4, 4), a new array."""',
            f"    def as_rotation_translation(self) -> tuple[{ARRAY}, {ARRAY}]:",
            '        """(R, p): the rotation matrix and the translation, new arrays."""',
        ]
    else:
        lines += [
            f"    def as_matrix(self) -> {ARRAY}:",
            '        """The rotation matrix R, (..., 3, 3), a new array."""',
        ]
    for rep in REPRESENTATIONS:
        params = ["self"]
        if rep.conventions:
            params += ["*", *(f"{c}: {CONVENTION_TYPES[c]}" for c in rep.conventions)]
        lines.append(
            f"    def as_{rep.name}{suffix}({', '.join(params)}) -> {_reader_type(rep, suffix)}:"
        )
        tail = ", and the translation p" if suffix else ""
        lines += docstring(f"The rotation as {rep.doc}{tail}.", "        ")
    del own
    return lines


def stub_functions() -> list[str]:
    """The module-level functions: rotation tolerance and projection."""
    return [
        "def get_rotation_tolerance() -> float:",
        '    """The rotation tolerance in force (ROTATION_TOLERANCE unless changed)."""',
        "def rotation_tolerance(value: float) -> AbstractContextManager[float]:",
        '    """Validate rotations with tolerance ``value`` inside a ``with`` block."""',
        f"def nearest_rotation_matrix(matrix: ArrayLike) -> {ARRAY}:",
        '    """The proper rotation nearest to ``matrix`` (..., 3, 3); det <= 0 is an error."""',
        '_Function = TypeVar("_Function", bound=Callable[..., Any])',
        "def checked(function: _Function) -> _Function:",
        '    """Check each call against its relation annotations at run time, as mypy does."""',
        "def info(file: TextIO | None = None) -> None:",
        '    """Print the version, the runtime path and why, and the optional parts found."""',
    ]


def stub_frame() -> list[str]:
    """Frame (geotypes._frame): typed ``Frame[N, B]`` from its literal names."""
    name, body = literal_var("point"), literal_var("body")
    return [
        '_FrameName = TypeVar("_FrameName", bound=str)',
        '_FrameBody = TypeVar("_FrameBody", bound=str)',
        "class Frame(Generic[_FrameName, _FrameBody]):",
        '    """A frame: point and orientation frame ``name``, fixed to ``body``."""',
        "    @overload",
        f"    def __init__(self: Frame[{name}, {name}], name: {name}, body: None = None)"
        " -> None: ...",
        "    @overload",
        f"    def __init__(self: Frame[{name}, {body}], name: {name}, body: {body}) -> None: ...",
        "    @overload",
        "    def __init__(self: Frame[Any, Any], name: str, body: str | None = None) -> None: ...  "
        "# type: ignore[overload-cannot-match]",
        "    @property",
        "    def name(self) -> _FrameName:",
        '        """The frame\'s point and orientation frame."""',
        "    @property",
        "    def body(self) -> _FrameBody:",
        '        """The body the frame is fixed to."""',
        "    def __eq__(self, other: object) -> bool: ...",
        "    def __hash__(self) -> int: ...",
    ]


#: The LiteralString TypeVar of each Frame field ``of`` reads: (argument, field) -> TypeVar.
FRAME_TYPEVARS = {
    ("frame", "name"): literal_var("point"),
    ("frame", "body"): literal_var("body"),
    ("ref", "name"): literal_var("ref_point"),
    ("ref", "body"): literal_var("ref_body"),
    ("coord", "name"): literal_var("coord_frame"),
}


def frame_params(
    mapping: rules.FrameMapping, variant: str, *, coord: bool
) -> tuple[dict[str, str], list[str]]:
    """The Frame parameters of ``of`` (or a query by frames) and the result's arguments.

    ``variant`` ``literal``: each field read is its LiteralString TypeVar (pyright and
    mypy keep the literals), a field not read is Any; ``str``: Any everywhere. With
    ``coord`` False a ``default`` coordinate frame is the reference frame's.
    """
    sources = list(mapping.sources)
    if mapping.coord == "default" and not coord:
        sources = [("ref", "name") if src == ("coord", "name") else src for src in sources]
    used = set(sources)
    params: dict[str, str] = {}
    operands = list(mapping.frames) + (["coord"] if coord else [])
    for operand in operands:
        fields = [
            FRAME_TYPEVARS[(operand, field)]
            if variant == "literal" and (operand, field) in used
            else "Any"
            for field in ("name", "body")
        ]
        params[operand] = f"Frame[{', '.join(fields)}]"
    args = [FRAME_TYPEVARS[src] if variant == "literal" else "Any" for src in sources]
    return params, args


def _of_coord_variants(mapping: rules.FrameMapping) -> tuple[bool, ...]:
    """Whether each literal overload of ``of`` takes ``coord=``: positions both ways."""
    return {"default": (False, True), "required": (True,)}.get(mapping.coord, (False,))


def stub_of(relation: rules.Relation) -> list[str]:
    """``<relation>.of(frame, ref, [numbers], [coord=])``: the long form's names from frames."""
    mapping = rules.FRAME_MAPPINGS[relation.name]
    arrays = constructor_arrays(relation)
    positional = [a for a in arrays if a != "*" and a.startswith("numbers")]
    keywords = [a for a in arrays if a != "*" and not a.startswith("numbers")]
    doc = f"The {relation.summary}, from frames: exactly the long form's names."
    lines: list[str] = []
    variants = [("literal", c) for c in _of_coord_variants(mapping)]
    variants.append(("str", mapping.coord in ("default", "required")))
    for variant, coord in variants:
        frames, args = frame_params(mapping, variant, coord=coord)
        params = ["cls", *(f"{o}: {frames[o]}" for o in mapping.frames), *positional]
        named = [f"coord: {frames['coord']}"] if coord else []
        if variant == "str" and mapping.coord == "default":
            named = [f"coord: {frames['coord']} = ..."]
        if named or keywords:
            params += ["*", *named, *keywords]
        sig = f"    def of({', '.join(params)}) -> {generic(relation.name, args)}:"
        if variant == "literal":
            sig += " ...  # pyright: ignore[reportOverlappingOverload]"
        else:  # the last overload carries the docstring
            sig += "  # type: ignore[overload-cannot-match]"
        lines += ["    @overload", "    @classmethod", sig]
    lines.append(f'        """{doc}"""')
    return lines


def stub_semantic_error() -> list[str]:
    """SemanticError, with the signature of ``geotypes._errors.SemanticError``."""
    cls = _errors.SemanticError
    signature = inspect.signature(cls.__init__)
    params = ["self"]
    star = False
    for param in list(signature.parameters.values())[1:]:
        if param.kind is param.KEYWORD_ONLY and not star:
            params.append("*")
            star = True
        default = " = None" if param.default is None else ""
        params.append(f"{param.name}: {param.annotation}{default}")
    skip = {"self", "message"}
    attrs = [(n, p.annotation) for n, p in signature.parameters.items() if n not in skip]
    doc = (cls.__doc__ or "").strip().splitlines()[0]
    lines = [f"class SemanticError({cls.__mro__[1].__name__}):", f'    """{doc}"""']
    lines += [f"    {name}: {annotation}" for name, annotation in attrs]
    lines.append(f"    def __init__({', '.join(params)}) -> None: ...")
    return lines


#: RelationGraph's queries: method name -> the relation it returns (the planner's kinds).
GRAPH_QUERIES = {method: kind + "Coord" for method, kind in KINDS.items()}


def stub_graph_query(method: str, relation: rules.Relation) -> list[str]:
    """A query's two overloads: literal names give the exact relation, plain str Any."""
    pin = dict([relation.pinned]) if relation.pinned else {}
    slots = [s for s in relation.slots if s not in pin]
    literal = {slot: literal_var(pin.get(slot, slot)) for slot in relation.slots}
    doc = f"The {relation.summary}, derived from the stored relations."
    params = ", ".join(f"{slot}: {literal[slot]}" for slot in slots)
    plain = ", ".join(f"{slot}: str" for slot in slots)
    exact = generic(relation.name, [literal[slot] for slot in relation.slots])
    loose = generic(relation.name, ["Any"] * len(relation.slots))
    return [
        "    @overload",
        f"    def {method}(self, {params}) -> {exact}: ...",
        "    @overload",
        f"    def {method}(self, {plain}) -> {loose}: ...  # type: ignore[overload-cannot-match]",
        *stub_graph_query_by_frames(method, relation),
        f'        """{doc}"""',
    ]


def stub_graph_query_by_frames(
    method: str, relation: rules.Relation, keywords: Sequence[str] = (), stamped: bool = False
) -> list[str]:
    """The query by frames (``graph.pose(tcp, base)``): the mapping of ``of``, the last
    overload (which carries the docstring) Any in every slot. A temporal query adds its
    ``keywords`` (``at=``, ...) and returns ``Stamped[...]``."""
    mapping = rules.FRAME_MAPPINGS[relation.name]
    lines: list[str] = []
    variants = [("literal", c) for c in _of_coord_variants(mapping)]
    variants.append(("str", mapping.coord in ("default", "required")))
    for variant, coord in variants:
        frames, args = frame_params(mapping, variant, coord=coord)
        params = ["self", *(f"{o}: {frames[o]}" for o in mapping.frames), "/"]
        if coord or keywords:
            params.append("*")
        if coord:
            default = " = ..." if variant == "str" and mapping.coord == "default" else ""
            params += [f"coord: {frames['coord']}{default}"]
        params += list(keywords)
        result = generic(relation.name, args)
        if stamped:
            result = f"Stamped[{result}]"
        sig = f"    def {method}({', '.join(params)}) -> {result}:"
        sig += " ..." if variant == "literal" else "  # type: ignore[overload-cannot-match]"
        lines += ["    @overload", sig]
    return lines


def stub_graph() -> list[str]:
    """GraphWarning and RelationGraph (geotypes.graph._store), queries typed from the table."""
    lines = [
        "class GraphWarning(UserWarning):",
        '    """A relation closed a cycle (geo-graph-cycle): kept, with its residual."""',
        "    code: str",
        "    relation: str",
        "    residual: dict[str, float]",
        "    def __init__(",
        "        self, message: str, *, relation: str, residual: Mapping[str, float]",
        "    ) -> None: ...",
        "",
        "",
        "# A name of a derivation's query, or a frame (its mapping as the queries').",
        "_Name: TypeAlias = str | Frame[Any, Any]",
        "",
        "",
        "class RelationGraph:",
        '    """Relations between rigid bodies, stored once and derived on demand."""',
        "    strict: bool",
        "    def __init__(self, strict: bool = False) -> None: ...",
        "    def attach(",
        "        self,",
        "        body: str,",
        "        *,",
        "        points: Iterable[str] = (),",
        "        orientation_frames: Iterable[str] = (),",
        "    ) -> None:",
        '        """Declare points and orientation frames fixed to ``body``."""',
        "    def add(",
        "        self, relation: Any, static: bool = False, source: str | None = None",
        "    ) -> None:",
        '        """Store a relation; refused (geo-graph-...), the graph is unchanged."""',
        "    def update(self, relation: Any) -> None:",
        '        """New numbers for a stored dynamic relation with the same names."""',
        "    def remove(self, relation: Any) -> None:",
        '        """Remove the stored relation with these semantics."""',
        "    def rigid(self, body: str, ref_body: str) -> None:",
        '        """Declare a zero twist between two bodies."""',
    ]
    for method, name in GRAPH_QUERIES.items():
        lines += stub_graph_query(method, rules.RELATIONS[name])
    lines += [
        "    def plan(self, kind: str, *names: _Name, **named: _Name) -> Any:",
        '        """The derivation of a query, as names-only steps."""',
        "    def derivable(self, kind: str, *names: _Name, **named: _Name) -> bool:",
        '        """Whether the query can be derived."""',
        "    def explain(self, kind: str, *names: _Name, **named: _Name) -> str:",
        '        """The derivation of a query as geotypes code that type-checks and runs."""',
        "    def check(self) -> list[Any]:",
        '        """Every diagnostic of the graph."""',
        "    def describe(self) -> str: ...",
        "    def to_dot(",
        "        self, highlight: Sequence[str] | None = None, refused: Iterable[Any] = ()",
        "    ) -> str: ...",
        "    def to_mermaid(",
        "        self, highlight: Sequence[str] | None = None, refused: Iterable[Any] = ()",
        "    ) -> str: ...",
        "    def render(",
        "        self,",
        "        path: str,",
        "        highlight: Sequence[str] | None = None,",
        "        refused: Iterable[Any] = (),",
        "    ) -> str: ...",
        "    def plot(",
        "        self, root: Frame[Any, Any] | str, ax: Any = None, *, scale: float | None = None",
        "    ) -> Any: ...",
        "    def to_dict(self) -> dict[str, Any]: ...",
        "    @classmethod",
        "    def from_dict(cls, data: Mapping[str, Any]) -> RelationGraph: ...",
        "    def to_json(self) -> str: ...",
        "    def __len__(self) -> int: ...",
    ]
    return lines


#: TemporalRelationGraph's extra keywords per query (time.md): time travel for poses,
#: declared estimates for velocities and accelerations.
TEMPORAL_EXTRA = {
    "pose": ("source_at: _Stamps | None = None", "fixed_body: str | None = None"),
    **dict.fromkeys(
        (
            "linear_velocity",
            "angular_velocity",
            "twist",
            "angular_acceleration",
            "linear_acceleration",
            "spatial_acceleration",
        ),
        ("estimate: Difference | None = None",),
    ),
}


def stub_temporal_query(method: str, relation: rules.Relation) -> list[str]:
    """A temporal query's overloads: as RelationGraph's, with ``at=``, wrapped in Stamped."""
    pin = dict([relation.pinned]) if relation.pinned else {}
    slots = [s for s in relation.slots if s not in pin]
    literal = {slot: literal_var(pin.get(slot, slot)) for slot in relation.slots}
    doc = f"The {relation.summary} at ``at`` (a stamp or N), as Stamped."
    keywords = ", ".join(["*", "at: _Stamps", *TEMPORAL_EXTRA.get(method, ())])
    params = ", ".join(f"{slot}: {literal[slot]}" for slot in slots)
    plain = ", ".join(f"{slot}: str" for slot in slots)
    exact = generic(relation.name, [literal[slot] for slot in relation.slots])
    loose = generic(relation.name, ["Any"] * len(relation.slots))
    by_frames = stub_graph_query_by_frames(
        method, relation, ["at: _Stamps", *TEMPORAL_EXTRA.get(method, ())], stamped=True
    )
    return [
        "    @overload",
        f"    def {method}(self, {params}, {keywords}) -> Stamped[{exact}]: ...",
        "    @overload",
        f"    def {method}(  # type: ignore[overload-cannot-match]",
        f"        self, {plain}, {keywords}",
        f"    ) -> Stamped[{loose}]: ...",
        *by_frames,
        f'        """{doc}"""',
    ]


def stub_temporal() -> list[str]:
    """Stamped, Difference, Readiness and TemporalRelationGraph (geotypes.graph._time)."""
    lines = [
        "# Integer nanoseconds: one stamp, or an integer array of N (a batch of N results).",
        "_Stamps = int | np.integer[Any] | NDArray[np.integer[Any]] | Sequence[int]",
        '_RelationT = TypeVar("_RelationT", covariant=True)',
        "",
        "",
        "class Stamped(Generic[_RelationT]):",
        '    """A relation and the stamps it holds at (None: static relations only)."""',
        "    @property",
        "    def relation(self) -> _RelationT: ...",
        "    @property",
        "    def stamp(self) -> int | NDArray[np.int64] | None: ...",
        "    @property",
        "    def source(self) -> str | None: ...",
        "    def __init__(",
        "        self, relation: _RelationT, stamp: Any, source: str | None = None",
        "    ) -> None: ...",
        "",
        "",
        "class TimeError(SemanticError):",
        '    """A refusal of TemporalRelationGraph (geo-time-...), with structured fields."""',
        "    relation: str | None",
        "    requested: int | None",
        "    oldest: int | None",
        "    newest: int | None",
        "    direction: str | None",
        "    before: int | None",
        "    after: int | None",
        "    index: int | None",
        "    stamp: int | None",
        "    oldest_kept: int | None",
        "    fixed_body: str | None",
        "    path: tuple[str, ...] | None",
        "    needed: str | None",
        "    window: tuple[int, int] | None",
        "    coord_frame: str | None",
        "    value: object",
        "    law: str | None",
        "    allowed: tuple[str, ...] | None",
        "",
        "",
        "class Difference:",
        '    """A declared finite difference of stored poses over interval_ns."""',
        "    @property",
        "    def interval_ns(self) -> int: ...",
        "    def __init__(self, interval_ns: int) -> None: ...",
        "",
        "",
        "class Readiness:",
        '    """Truthy when a query can be answered; else the series still missing."""',
        "    ready: bool",
        "    missing: tuple[str, ...]",
        "    reason: str",
        "    def __bool__(self) -> bool: ...",
        "",
        "",
        "class TemporalRelationGraph:",
        '    """Relations at integer-nanosecond stamps, derived at any time (time.md)."""',
        "    window_ns: int | None",
        "    def __init__(self, window_ns: int | None = None) -> None: ...",
        "    def attach(",
        "        self,",
        "        body: str,",
        "        *,",
        "        points: Iterable[str] = (),",
        "        orientation_frames: Iterable[str] = (),",
        "    ) -> None: ...",
        "    def rigid(self, body: str, ref_body: str) -> None: ...",
        "    def add(",
        "        self, relation: Any, static: bool = True, source: str | None = None",
        "    ) -> None:",
        '        """Store a relation valid at all times (stamp None)."""',
        "    def add_series(",
        "        self,",
        "        batch: Any,",
        "        stamps: _Stamps,",
        "        interpolation: str | None = None,",
        "        max_gap_ns: int | None = None,",
        "        source: str | None = None,",
        "    ) -> None:",
        '        """Store a batch at strictly increasing integer-nanosecond stamps."""',
        "    def append(self, relation: Any, stamp: int, replace: bool = False) -> None:",
        '        """Add one sample to the series of these semantics (streaming)."""',
        "    def remove(self, relation: Any) -> None: ...",
    ]
    for method, name in GRAPH_QUERIES.items():
        lines += stub_temporal_query(method, rules.RELATIONS[name])
    lines += [
        "    def snapshot(self, at: int) -> RelationGraph:",
        '        """Every relation at one stamp, as a RelationGraph."""',
        "    def window(self, relation_or_names: Any) -> tuple[int, int]: ...",
        "    def latest_common(self, kind: str, *names: _Name, **named: _Name) -> int | None: ...",
        "    def ready(",
        "        self, kind: str, *names: _Name, at: _Stamps, **named: _Name",
        "    ) -> Readiness: ...",
        "    def explain(",
        "        self,",
        "        kind: str,",
        "        *names: _Name,",
        "        at: _Stamps,",
        "        estimate: Difference | None = None,",
        "        **named: _Name,",
        "    ) -> str: ...",
        "    def __len__(self) -> int: ...",
    ]
    return lines


def render_stub() -> str:
    """The whole ``__init__.pyi``."""
    classes = list(rules.RELATIONS.values())
    slots = list(rules.SLOT_LABELS)
    body: list[str] = []
    for relation in classes:
        body += ["", "", *stub_relation(relation)]
    text = "\n".join(body)
    used_fresh = sorted(
        set(re.findall(r"\b_[A-Z][A-Za-z]*\b", text))
        - {*(class_var(s) for s in slots), *(literal_var(s) for s in slots)}
        - set(CONVENTION_TYPES.values())
        - {"_Factor"}
    )
    functions = [
        "checked",
        "get_rotation_tolerance",
        "info",
        "nearest_rotation_matrix",
        "rotation_tolerance",
    ]
    graph_exports = [
        "Difference",
        "GraphWarning",
        "Readiness",
        "RelationGraph",
        "Stamped",
        "TemporalRelationGraph",
        "TimeError",
    ]
    exports = sorted(
        [
            "Lit",
            "ROTATION_TOLERANCE",
            "SemanticError",
            "Frame",
            *(r.name for r in classes),
            *(any_names_alias(r.name) for r in classes),
            *functions,
        ]
    )
    exports = sorted([*exports, *graph_exports])
    head = [
        '"""The typed interface of geotypes.',
        "",
        "Generated by tools/generate.py from geotypes.rules; do not edit. Run",
        "``python tools/generate.py`` after changing the rules table.",
        '"""',
        "",
        "from collections.abc import Callable, Iterator",
        "from contextlib import AbstractContextManager",
        "from typing import Any, Final, Generic, TextIO, TypeAlias, TypeVar, overload",
        "from typing import Literal as Lit",
        "",
        "import numpy as np",
        "from numpy.typing import ArrayLike, DTypeLike, NDArray",
        "from typing_extensions import LiteralString",
        "",
        "# Another library's rotations (an optional extra; Any when it is not installed).",
        "from scipy.spatial.transform import Rotation",
        "",
        "__all__ = [",
        *(f'    "{name}",' for name in exports),
        "]",
        "",
        "#: How far from orthonormal (with det +1) a rotation matrix may be, by default.",
        "ROTATION_TOLERANCE: Final[float]",
        "",
        "# The conventions of Euler angles: an axis sequence and intrinsic or extrinsic.",
        f"_EulerAxes = Lit[{', '.join(repr(a) for a in EULER_AXES)}]",
        f"_EulerKind = Lit[{', '.join(repr(k) for k in EULER_KINDS)}]",
        "",
        "# A real factor of the arithmetic of like relations: a number, or one per relation.",
        "_Factor = float | np.floating[Any] | np.integer[Any] | NDArray[np.floating[Any]]"
        " | NDArray[np.integer[Any]] | list[float]",
        "",
        "# One invariant TypeVar per slot: the class type parameters.",
        *(f'{class_var(s)} = TypeVar("{class_var(s)}", bound=str)' for s in slots),
        "",
        "# Constructors: bound to LiteralString so that pyright keeps literal names.",
        *(f'{literal_var(s)} = TypeVar("{literal_var(s)}", bound=LiteralString)' for s in slots),
        "",
        "# Method-level TypeVars: names an operation relates that the subject does not hold.",
        *(f'{name} = TypeVar("{name}", bound=str)' for name in used_fresh),
        "",
        "",
        *stub_functions(),
        "",
        "",
        *stub_semantic_error(),
        "",
        "",
        *stub_frame(),
    ]
    graph = ["", "", "from collections.abc import Iterable, Mapping, Sequence", "", ""]
    graph += stub_graph()
    graph += ["", "", *stub_temporal()]
    aliases = [
        "",
        "",
        "# Relations whose names are not known statically: Any in every slot (README,",
        '# "Annotating real code"). Compatible both ways with every relation of the class.',
        *stub_any_names_aliases(classes),
    ]
    return "\n".join(head) + text + "\n".join(graph) + "\n".join(aliases) + "\n"


def any_names_alias(relation: str) -> str:
    """The name of the alias for a relation with unknown names: ``AnyPositionCoord``."""
    return f"Any{relation}"


def stub_any_names_aliases(classes: Sequence[rules.Relation]) -> list[str]:
    return [
        f"{any_names_alias(r.name)}: TypeAlias = {r.name}[{', '.join('Any' for _ in r.slots)}]"
        for r in classes
    ]


# --------------------------------------------------------------------------
# The reference tables (docs/reference.md).
# --------------------------------------------------------------------------


def operand_label(op: rules.Operation, operand: str) -> str:
    """The contract's notation: S the subject, A a sole argument, else the parameter name."""
    if operand == "self":
        return "S"
    if len(op.relation_params) == 1:
        return "A"
    return operand


def ref_label(op: rules.Operation, ref: Ref) -> str:
    if ref[1] == rules.NAME:  # a name parameter: the name itself
        return ref[0]
    return f"{operand_label(op, ref[0])}.{ref[1]}"


def code(text: str) -> str:
    return f"`{text}`"


def table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return "\n".join(lines)


def relations_table() -> str:
    rows = []
    for relation in rules.RELATIONS.values():
        shape = f"{relation.shape}: {relation.numbers}" if relation.coordinate else "—"
        summary = relation.summary
        if relation.pinned:
            summary += f"; pinned: {relation.pinned[0]} = {relation.pinned[1]}"
        rows.append((code(relation.name), code(", ".join(relation.slots)), shape, summary))
    return table(("class", "type parameters", "numbers (shape)", "summary"), rows)


def operations_table() -> str:
    rows = []
    for op in rules.OPERATIONS.values():
        method = ("classmethod " if op.classmethod else "") + code(op.name)
        args = ", ".join(f"{p.name}: {p.kind}" for p in op.params) or "—"
        constraints = (
            "; ".join(
                f"{ref_label(op, c.given)} = {ref_label(op, c.expected)}" for c in op.constraints
            )
            or "—"
        )
        if op.forms:  # integrate: the common constraints and those of one form
            forms = " or ".join(
                f"{form.name} ("
                + "; ".join(
                    f"{ref_label(op, c.given)} = {ref_label(op, c.expected)}"
                    for c in form.constraints
                )
                + ")"
                for form in op.forms
            )
            constraints += f"; and one form: {forms}"
        if op.result.kind == "float":
            result = "float"
        else:
            result = generic(op.result.kind, [ref_label(op, ref) for ref in op.result.slots])
        rows.append((code(op.owner), method, args, constraints, result))
    legend = (
        "S is the subject, A the argument (a parameter's name where there are several); "
        "`A.ref_point = S.point` reads \"the argument's reference point must equal the "
        "subject's point\"."
    )
    header = ("class", "method", "arguments", "constraints", "result")
    return legend + "\n\n" + table(header, rows)


def codes_table() -> str:
    rows = [
        (code(c.name), c.description, "yes" if c.default_enabled else "**no** (opt in)")
        for c in rules.CODES
    ]
    return table(("error code", "reports", "on by default"), rows)


def graph_codes_table() -> str:
    rows = [(code(c.name), c.description) for c in rules.GRAPH_CODES]
    rows.append((code("geo-name"), "an empty name, in add, attach or a query"))
    return table(("code", "RelationGraph refuses when"), rows)


FRAMES_DOC = ROOT / "docs" / "frames.md"

_FRAME_FIELD = {"name": "{}", "body": "{}.body"}
_FRAME_ARG = {"frame": "f", "ref": "r", "coord": "coord"}
_COORD_WORDS = {
    "none": "no coordinate frame",
    "pinned": "pinned: `r` (no parameter)",
    "default": "`coord=` (a Frame), default `r`",
    "required": "`coord=` (a Frame), **required**",
}


def frames_table() -> str:
    """The mapping of ``of`` (rules.FRAME_MAPPINGS): the name each slot takes from frames."""
    rows = []
    for name, mapping in rules.FRAME_MAPPINGS.items():
        relation = rules.RELATIONS[name]
        numbers = ", numbers" if relation.coordinate else ""
        coord = ", coord=..." if mapping.coord in ("default", "required") else ""
        call = f"{name}.of({', '.join(_FRAME_ARG[f] for f in mapping.frames)}{numbers}{coord})"
        slots = ", ".join(
            f"{slot} = {_FRAME_FIELD[field].format(_FRAME_ARG[operand])}"
            for slot, (operand, field) in zip(relation.slots, mapping.sources, strict=True)
        )
        rows.append((code(call), slots, _COORD_WORDS[mapping.coord]))
    return table(("call", "names of the relation", "coordinate frame"), rows)


def render_frames_doc(current: str) -> str:
    """docs/frames.md with its generated table replaced."""
    name = "frames"
    block = f"{begin(name)}\n{frames_table()}\n{end(name)}"
    pattern = re.compile(re.escape(begin(name)) + r".*?" + re.escape(end(name)), re.DOTALL)
    return pattern.sub(lambda _: block, current, count=1)


SECTIONS = {"relations": relations_table, "operations": operations_table, "codes": codes_table}
SECTIONS["graph_codes"] = graph_codes_table


def time_codes_table() -> str:
    rows = [
        (code(c.name), c.description, ", ".join(f"`{f}`" for f in rules.TIME_FIELDS[c.name]))
        for c in rules.TIME_CODES
    ]
    return table(("code", "TemporalRelationGraph refuses when", "fields"), rows)


#: Generated sections of docs/time-guide.md and of the README's "Time" section.
TIME_SECTIONS = {"time_codes": time_codes_table}


def begin(name: str) -> str:
    return f"<!-- BEGIN GENERATED: {name} -->"


def end(name: str) -> str:
    return f"<!-- END GENERATED: {name} -->"


def render_readme(current: str | None, sections: dict[str, Callable[[], str]] | None = None) -> str:
    """docs/reference.md (or ``sections`` of another document) with only the text between
    each pair of markers replaced."""
    text = current if current is not None else "# Reference\n"
    for name, render in (SECTIONS if sections is None else sections).items():
        block = f"{begin(name)}\n{render()}\n{end(name)}"
        pattern = re.compile(re.escape(begin(name)) + r".*?" + re.escape(end(name)), re.DOTALL)
        if pattern.search(text) is not None:
            start, stop = next(pattern.finditer(text)).span()
            text = text[:start] + block + text[stop:]
        else:
            text = text.rstrip("\n") + "\n\n" + block + "\n"
    return text


# --------------------------------------------------------------------------
# Main.
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Output:
    path: Path
    text: str


def outputs() -> list[Output]:
    errors = table_errors()
    if errors:
        raise SystemExit("rules table inconsistent:\n  " + "\n  ".join(errors))
    reference = REFERENCE.read_text(encoding="utf-8") if REFERENCE.exists() else None
    guide = TIME_GUIDE.read_text(encoding="utf-8") if TIME_GUIDE.exists() else None
    return [
        Output(STUB, render_stub()),
        Output(PY_TYPED, "partial\n"),
        Output(REFERENCE, render_readme(reference)),
        Output(TIME_GUIDE, render_readme(guide, TIME_SECTIONS)),
        *(
            [Output(README, render_readme(README.read_text(encoding="utf-8"), TIME_SECTIONS))]
            if README.exists()
            else []
        ),
        *(
            [Output(FRAMES_DOC, render_frames_doc(FRAMES_DOC.read_text(encoding="utf-8")))]
            if FRAMES_DOC.exists()
            else []
        ),
    ]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if anything is stale")
    args = parser.parse_args(argv)
    stale = []
    for out in outputs():
        current = out.path.read_text(encoding="utf-8") if out.path.exists() else None
        if current == out.text:
            continue
        stale.append(out.path)
        if not args.check:
            out.path.parent.mkdir(parents=True, exist_ok=True)
            out.path.write_text(out.text, encoding="utf-8")
    for path in stale:
        verb = "out of date" if args.check else "wrote"
        print(f"{verb}: {path.relative_to(ROOT)}")
    if args.check and stale:
        print("run `python tools/generate.py` to regenerate", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
