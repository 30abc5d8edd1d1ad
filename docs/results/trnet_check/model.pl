% Empirical action model: observed input vectors and, per (state, action),
% the most frequent input vector at which the active rule changed.
fluent(x1).
fluent(x2).
fluent(x3).
fluent(x4).
fluent(x5).
fluent(x6).
fluent(x7).
fluent(x8).
fluent(x9).
constraint(((\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, \+ x6, x7, \+ x8, \+ x9) ; (\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, \+ x2, \+ x3, x4, \+ x5, \+ x6, \+ x7, x8, \+ x9) ; (\+ x1, \+ x2, \+ x3, x4, x5, \+ x6, \+ x7, \+ x8, x9) ; (\+ x1, \+ x2, \+ x3, x4, x5, \+ x6, \+ x7, x8, \+ x9) ; (\+ x1, \+ x2, x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, \+ x2, x3, x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, \+ x2, x3, x4, x5, \+ x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, x2, x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9) ; (\+ x1, x2, x3, x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9) ; (x1, x2, x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9) ; (x1, x2, x3, x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9))).
action(move, (\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9), [x4, x5, x9], []).
action(turn_ccw, (\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, \+ x6, x7, \+ x8, \+ x9), [], [x7]).
action(turn_ccw, (\+ x1, \+ x2, \+ x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9), [], [x6]).
action(turn_ccw, (\+ x1, \+ x2, \+ x3, x4, \+ x5, \+ x6, \+ x7, x8, \+ x9), [x3], [x8]).
action(turn_cw, (\+ x1, \+ x2, \+ x3, x4, x5, \+ x6, \+ x7, \+ x8, x9), [x3], [x9]).
action(turn_ccw, (\+ x1, \+ x2, \+ x3, x4, x5, \+ x6, \+ x7, x8, \+ x9), [x3], [x8]).
action(move, (\+ x1, \+ x2, x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9), [x2], []).
action(move, (\+ x1, \+ x2, x3, x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9), [x2], []).
action(move, (\+ x1, \+ x2, x3, x4, x5, \+ x6, \+ x7, \+ x8, \+ x9), [x2], [x5]).
action(grab, (\+ x1, x2, x3, \+ x4, \+ x5, x6, \+ x7, \+ x8, \+ x9), [x1], []).
action(grab, (\+ x1, x2, x3, x4, \+ x5, \+ x6, \+ x7, \+ x8, \+ x9), [x1], []).
