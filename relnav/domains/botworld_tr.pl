% Nilsson's hand-written T-R tree for bar grabbing in Botworld (Nilsson 2000, §VII-A),
% written as a T-R program (relnav/tr/program.py describes the format).
%
%   Grabbing <-grab- At-bar & Facing-bar <-move- Facing-bar <-turn- On-midline
%            <-move- Facing-midline <-turn- T
%
% Nilsson's single durative `turn` is the pair turn_ccw / turn_cw, chosen by the
% percepts ccwb (turn ccw to face the bar's normal) and ccwg (turn ccw to face the
% preparatory area): the bot always turns the shorter way.
tr_program(grab_bar).
tr_doc(grab_bar, "Nilsson's bar-grabbing T-R tree (Botworld).").
tr_rule(grab_bar, 1, grabbing, nil).
tr_rule(grab_bar, 2, (at_bar, facing_bar), ballistic(grab)).
tr_rule(grab_bar, 3, facing_bar, durative(move)).
tr_rule(grab_bar, 4, (on_midline, ccwb), durative(turn_ccw)).
tr_rule(grab_bar, 5, on_midline, durative(turn_cw)).
tr_rule(grab_bar, 6, facing_midline, durative(move)).
tr_rule(grab_bar, 7, ccwg, durative(turn_ccw)).
tr_rule(grab_bar, 8, true, durative(turn_cw)).
