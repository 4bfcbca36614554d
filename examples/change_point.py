"""The seed paper's worked example, done right: change the point of a position.

The position of e1|C w.r.t. f|D, in [r], becomes the position of e2|C w.r.t.
f|D by composing it with the position of e2|C w.r.t. e1|C in the same frame.
No annotations: the names given to the constructors become the types.
"""

from geotypes import PositionCoord

# The position of point e1 on body C w.r.t. point f on body D, in frame [r].
e1_from_f = PositionCoord("e1", "C", "f", "D", "r", [1.0, 2.0, 3.0])
# The position of e2 on C w.r.t. e1 on C, in [r]: fixed by C's geometry.
e2_from_e1 = PositionCoord("e2", "C", "e1", "C", "r", [0.5, 0.0, 0.0])

e2_from_f = e1_from_f.change_point(e2_from_e1)
print(e2_from_f)
