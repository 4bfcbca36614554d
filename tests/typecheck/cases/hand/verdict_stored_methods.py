"""An operation stored in a variable, then called (issue 9).

mypy gives such a call no method hook, but a function hook by the variable's name;
the callee's declared type says which operation it is, and the plugin checks the call
as the operation, in its words (``geotypes_mypy/_stored.py``): a stored class method
(``make = WrenchCoord.from_force_torque``) and a stored unbound operation
(``compose = PositionCoord.compose``, subject first). A stored *bound* method has its
subject's names fixed in its signature, and mypy's own ``[arg-type]`` reports a
mismatch. An operation passed uncalled to another function (``map(PositionCoord.compose,
xs, ys)``) is never called where the plugin sees it: with the plugin's covariant names
(see verdict_joins.py) mypy's inference accepts mismatched names there, and only the
runtime refuses them; call it in a lambda to have it checked."""

from typing_extensions import reveal_type

from geotypes import ForceCoord, PositionCoord, TorqueCoord, WrenchCoord

P = [1.0, 2.0, 3.0]


def correct_stored_bound_method() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    then = a_b.compose
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['A'], Literal['c'], Literal['C'], Literal['r']]"
    reveal_type(then(b_c))


def correct_stored_unbound_operation() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    compose = PositionCoord.compose
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['A'], Literal['c'], Literal['C'], Literal['r']]"
    reveal_type(compose(a_b, b_c))
    operations = {"then": PositionCoord.compose}
    # N: Revealed type is "geotypes.PositionCoord[Literal['a'], Literal['A'], Literal['c'], Literal['C'], Literal['r']]"
    reveal_type(operations["then"](a_b, b_c))


def correct_stored_class_method() -> None:
    make = WrenchCoord.from_force_torque
    force = ForceCoord("E", "C", "r", P)
    torque = TorqueCoord("e", "E", "C", "r", P)
    # N: Revealed type is "geotypes.WrenchCoord[Literal['e'], Literal['E'], Literal['C'], Literal['r']]"
    reveal_type(make(force, torque))


def correct_a_lambda_is_checked() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    b_c = PositionCoord("b", "B", "c", "C", "r", P)
    # N: Revealed type is "list[geotypes.PositionCoord[Literal['a'], Literal['A'], Literal['c'], Literal['C'], Literal['r']]]"
    reveal_type(list(map(lambda x, y: x.compose(y), [a_b], [b_c])))


def broken_stored_unbound_operation() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    x_y = PositionCoord("x", "X", "y", "Y", "r", P)
    compose = PositionCoord.compose
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "x")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "B", given "X")
    compose(a_b, x_y)


def broken_stored_unbound_operation_in_a_dict() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    x_y = PositionCoord("x", "X", "y", "Y", "r", P)
    operations = {"then": PositionCoord.compose}
    # E[geo-point]: PositionCoord.compose: the point of the argument must equal the reference point of the subject (expected "b", given "x")
    # E[geo-body]: PositionCoord.compose: the body of the argument must equal the reference body of the subject (expected "B", given "X")
    operations["then"](a_b, x_y)


def broken_stored_class_method() -> None:
    make = WrenchCoord.from_force_torque
    force = ForceCoord("D", "C", "r", P)
    torque = TorqueCoord("e", "E", "C", "r", P)
    # E[geo-body]: WrenchCoord.from_force_torque: the body of the argument 'force' must equal the body of the argument 'torque' (expected "E", given "D")
    make(force, torque)


def static_stored_bound_method_mismatch() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    x_y = PositionCoord("x", "X", "y", "Y", "r", P)
    then = a_b.compose
    # E[arg-type]: Argument 1 has incompatible type "PositionCoord[Literal['x'], Literal['X'], Literal['y'], Literal['Y'], Literal['r']]"; expected "PositionCoord[Literal['b'], Literal['B'], Literal['y'], Literal['Y'], Literal['r']]"
    then(x_y)


def static_unbound_operation_passed_to_map() -> None:
    a_b = PositionCoord("a", "A", "b", "B", "r", P)
    x_y = PositionCoord("x", "X", "y", "Y", "r", P)
    list(map(PositionCoord.compose, [a_b], [x_y]))  # not seen statically (see above)


def runtime_unbound_operation_passed_to_map() -> None:
    static_unbound_operation_passed_to_map()
