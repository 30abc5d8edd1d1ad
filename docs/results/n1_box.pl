% T-R program learned by Squish (box).
% N1, 5 teacher runs, seed 0
tr_program(squish_box).
% node 1: 5 vectors, depth 0, achieves goal
tr_rule(squish_box, 1,
    (grabbing, at_bar, facing_bar, on_midline, \+ facing_midline, \+ ccwb),
    nil).
% node 2: 5 vectors, depth 1, achieves node 1
tr_rule(squish_box, 2,
    (\+ grabbing, at_bar, facing_bar, on_midline, \+ facing_midline, \+ ccwb),
    ballistic(grab)).
% node 3: 142 vectors, depth 2, achieves node 2
tr_rule(squish_box, 3,
    (\+ grabbing, \+ at_bar, facing_bar, on_midline, \+ facing_midline, \+ ccwb),
    durative(move)).
% node 4: 123 vectors, depth 3, achieves node 3
tr_rule(squish_box, 4,
    (\+ grabbing, \+ at_bar, \+ facing_bar, on_midline, \+ ccwb),
    durative(turn_cw)).
% node 5: 79 vectors, depth 3, achieves node 3
tr_rule(squish_box, 5,
    (\+ grabbing, \+ at_bar, \+ facing_bar, on_midline, ccwb, \+ ccwg),
    durative(turn_ccw)).
% node 6: 61 vectors, depth 4, achieves node 4
tr_rule(squish_box, 6,
    (\+ grabbing, \+ at_bar, \+ facing_bar, \+ on_midline, facing_midline, \+ ccwb, \+ ccwg),
    durative(move)).
% node 7: 106 vectors, depth 4, achieves node 5
tr_rule(squish_box, 7,
    (\+ grabbing, \+ at_bar, \+ facing_bar, \+ on_midline, facing_midline, ccwb, \+ ccwg),
    durative(move)).
% node 8: 156 vectors, depth 5, achieves node 6
tr_rule(squish_box, 8,
    (\+ grabbing, \+ at_bar, \+ facing_bar, \+ on_midline, \+ ccwg),
    durative(turn_cw)).
% node 9: 58 vectors, depth 5, achieves node 7
tr_rule(squish_box, 9,
    (\+ grabbing, \+ at_bar, \+ facing_bar, \+ on_midline, \+ ccwg),
    durative(turn_cw)).
