"""relnav.buildings.geometry.joining_pieces: the pieces of two split places a link joins
(one function for the OSM and the IndoorGML importers)."""
from __future__ import annotations

from relnav.buildings.geometry import joining_pieces, rect_distance

# an L of two pieces (0: the body, 1: the foot) and a room east of it touching both
L_BODY, L_FOOT = (0.0, 0.0, 4.0, 10.0), (4.0, 0.0, 8.0, 2.0)
EAST = (8.0, 0.0, 12.0, 10.0)


def test_open_link_takes_the_longest_wall():
    north = (0.0, 10.0, 8.0, 12.0)             # 4 m along the body, nothing along the foot
    assert joining_pieces([L_BODY, L_FOOT], [north]) == (0, 0)
    assert joining_pieces([L_BODY, L_FOOT], [EAST]) == (1, 0)        # only the foot touches it
    assert joining_pieces([north], [L_BODY, L_FOOT]) == (0, 0)


def test_no_touching_pieces_give_the_first_ones():
    far = (50.0, 50.0, 51.0, 51.0)
    assert joining_pieces([L_BODY, L_FOOT], [far]) == (0, 0)
    assert joining_pieces([], [far]) == (0, 0)


def test_ties_go_to_the_larger_pieces_whichever_place_comes_first():
    # a: three pieces in a row; b: two pieces below a's ends
    a = [(0.0, 2.0, 2.0, 4.0), (2.0, 2.0, 4.0, 4.0), (4.0, 2.0, 6.0, 4.0)]
    b = [(4.0, 0.0, 6.0, 2.0), (0.0, 0.0, 2.0, 2.0)]
    # walls of 2 m: a0-b1 (i + j = 1) and a2-b0 (i + j = 2)
    assert joining_pieces(a, b) == (0, 1)
    assert joining_pieces(b, a) == (1, 0)       # the same wall (first in order would be b0-a2)
    # lengths within the tolerance are equal
    b2 = [(4.0, 0.0, 6.0, 2.0), (0.0, 0.0, 2.0 - 1e-12, 2.0)]
    assert joining_pieces(a, b2) == (0, 1)


def test_a_door_joins_the_touching_pieces_at_it():
    door = (8.0, 1.0)                            # on the foot's east wall
    assert joining_pieces([L_BODY, L_FOOT], [EAST], door) == (1, 0)
    # a door far from every touching pair: the nearest pair of pieces
    assert joining_pieces([L_BODY, L_FOOT], [EAST], (2.0, 20.0)) == (0, 0)


def test_rect_distance():
    assert rect_distance((1.0, 1.0), (0.0, 0.0, 2.0, 2.0)) == 0.0
    assert rect_distance((5.0, 6.0), (0.0, 0.0, 2.0, 2.0)) == 5.0
