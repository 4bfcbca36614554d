"""The seed paper's worked mistake: change_point with the wrong reference point.

The argument is the position of e2|C w.r.t. e3|C, but the subject's point is
e1: the reference point of the argument must be the point of the subject.
mypy with the geotypes plugin rejects the call; run anyway, it raises the same
message.
"""

from geotypes import PositionCoord

e1_from_f = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
e2_from_e3 = PositionCoord("e2", "C", "e3", "C", "r", [0.5, 0.0, 0.0])

e2_from_f = e1_from_f.change_point(e2_from_e3)  # expect: geo-point
print(e2_from_f)
