% Abstract action model of Botworld for the T-R analysis (prolog/relnav_tr.pl).
%
% A state is the set of true fluents.  Durative actions are described by their
% *eventual* effect under continuous execution (Nilsson's regression property for
% durative actions): e.g. moving while facing the bar eventually brings the bot to
% the bar.  action(Name, Pre, Add, Del) is one conditional effect of Name.
fluent(grabbing).
fluent(at_bar).
fluent(facing_bar).
fluent(on_midline).
fluent(facing_midline).
fluent(ccwb).          % turning ccw is the shorter way to the bar's normal
fluent(ccwg).          % turning ccw is the shorter way to the preparatory area

% Holding the bar means being at it and facing it.
constraint((grabbing -> (at_bar, facing_bar) ; true)).
% Facing the bar means heading along its normal: no turn is needed.
constraint((facing_bar -> \+ ccwb ; true)).
% "Should turn ccw to face the preparatory area" is false when already facing it.
constraint((facing_midline -> \+ ccwg ; true)).

init([]).
init([ccwg]).
init([on_midline]).
init([on_midline, ccwb]).

action(grab, (at_bar, facing_bar), [grabbing], []).
action(move, facing_bar, [at_bar], []).
action(move, (facing_midline, \+ facing_bar), [on_midline], [facing_midline]).
action(turn_ccw, on_midline, [facing_bar], [ccwb]).
action(turn_ccw, \+ on_midline, [facing_midline], [ccwg]).
action(turn_cw, on_midline, [facing_bar], [ccwb]).
action(turn_cw, \+ on_midline, [facing_midline], [ccwg]).
