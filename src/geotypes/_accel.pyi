# The compiled engine of the single-relation operations (_accel.c; see _relation).

from collections.abc import Callable

KERNELS: tuple[str, ...]

def set_memo(enabled: bool, /) -> bool: ...
def fold_poses(numbers: list[object], inverted: tuple[bool, ...], /) -> object: ...
def series_at(
    stamps: object,
    numbers: object,
    t: int,
    law: int,
    max_gap: int | None,
    cls: type,
    names: tuple[str, ...],
    /,
) -> object: ...
def configure(names_slot: object, numbers_slot: object, /) -> None: ...
def operation(
    fallback: Callable[..., object],
    is_classmethod: bool,
    name: str,
    qualname: str,
    doc: str,
    types: tuple[type, ...],
    params: tuple[str, ...],
    slots: tuple[int, ...],
    shapes: tuple[tuple[int, ...] | None, ...],
    constraints: tuple[tuple[int, int, int, int], ...],
    result_type: type,
    sources: tuple[tuple[int, int], ...],
    share: int,
    kernel: str | None,
    /,
) -> object: ...
