% T-R program learned by Squish (nn).
% N1, 5 teacher runs, seed 0
tr_program(squish_nn).
tr_features(squish_nn, [grabbing, at_bar, facing_bar, on_midline, facing_midline, ccwb, ccwg]).
% node 1: 5 vectors, depth 0, achieves goal
tr_rule(squish_nn, 1,
    (nn(squish_nn, 1)),
    nil).
% node 2: 5 vectors, depth 1, achieves node 1
tr_rule(squish_nn, 2,
    (nn(squish_nn, 2)),
    ballistic(grab)).
% node 3: 142 vectors, depth 2, achieves node 2
tr_rule(squish_nn, 3,
    (nn(squish_nn, 3)),
    durative(move)).
% node 4: 123 vectors, depth 3, achieves node 3
tr_rule(squish_nn, 4,
    (nn(squish_nn, 4)),
    durative(turn_cw)).
% node 5: 79 vectors, depth 3, achieves node 3
tr_rule(squish_nn, 5,
    (nn(squish_nn, 5)),
    durative(turn_ccw)).
% node 6: 61 vectors, depth 4, achieves node 4
tr_rule(squish_nn, 6,
    (nn(squish_nn, 6)),
    durative(move)).
% node 7: 106 vectors, depth 4, achieves node 5
tr_rule(squish_nn, 7,
    (nn(squish_nn, 7)),
    durative(move)).
% node 8: 156 vectors, depth 5, achieves node 6
tr_rule(squish_nn, 8,
    (nn(squish_nn, 8)),
    durative(turn_cw)).
% node 9: 58 vectors, depth 5, achieves node 7
tr_rule(squish_nn, 9,
    (nn(squish_nn, 9)),
    durative(turn_cw)).
tr_proto(squish_nn, 1, [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]).
tr_proto(squish_nn, 1, [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0]).
tr_proto(squish_nn, 2, [0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]).
tr_proto(squish_nn, 2, [0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 1.0]).
tr_proto(squish_nn, 3, [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]).
tr_proto(squish_nn, 3, [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0]).
tr_proto(squish_nn, 4, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0]).
tr_proto(squish_nn, 4, [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0]).
tr_proto(squish_nn, 5, [0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0]).
tr_proto(squish_nn, 5, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0]).
tr_proto(squish_nn, 6, [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]).
tr_proto(squish_nn, 7, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0]).
tr_proto(squish_nn, 8, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]).
tr_proto(squish_nn, 8, [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]).
tr_proto(squish_nn, 8, [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]).
tr_proto(squish_nn, 9, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]).
tr_proto(squish_nn, 9, [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]).
tr_proto(squish_nn, 9, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0]).
