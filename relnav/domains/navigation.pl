% relnav domain: finding the entrance hall of a building (Cocora et al. 2006).
%
% A data file (read by relnav's safe loader, never consulted).  The state is
% the robot's place, in/1; everything else is a static fact of the world:
% labels ro/1 (room), hPass/1 (corridor, hall), vPass/1 (stairs, elevator),
% eExit/1 (emergency exit), main/1 (entrance hall), doors con/2 (symmetric),
% floor/2, and the background knowledge defined at the end of this file.
%
% action(Action, SuccessProbability, Precondition, SuccessOutcome): the
% abstract action  Outcome <-p:Action- Precondition  of the paper; on failure
% (probability 1-p) the robot stays where it is.  Names follow Fig. 2:
% goto<From><To> with R = room, HP = horizontal passage, VP = vertical
% passage, EE = emergency exit, M = entrance hall; gotoVPLC goes from a
% vertical passage to its lowest connected place (towards the ground floor).
% A vertical passage reaches the entrance hall only by gotoVPLC.

fluent(in/1).

world_predicate(ro/1).
world_predicate(hPass/1).
world_predicate(vPass/1).
world_predicate(eExit/1).
world_predicate(main/1).
world_predicate(con/2).
world_predicate(floor/2).
world_predicate(place/1).

background(lowestconnected/2).
background(lowest_floor/2).

action(gotoRR(R, R1),   0.9, [in(R), ro(R), con(R, R1), ro(R1)],       [in(R1)]).
action(gotoRHP(R, R1),  0.9, [in(R), ro(R), con(R, R1), hPass(R1)],    [in(R1)]).
action(gotoRVP(R, R1),  0.9, [in(R), ro(R), con(R, R1), vPass(R1)],    [in(R1)]).
action(gotoREE(R, R1),  0.9, [in(R), ro(R), con(R, R1), eExit(R1)],    [in(R1)]).
action(gotoRM(R, R1),   0.9, [in(R), ro(R), con(R, R1), main(R1)],     [in(R1)]).
action(gotoHPR(R, R1),  0.9, [in(R), hPass(R), con(R, R1), ro(R1)],    [in(R1)]).
action(gotoHPHP(R, R1), 0.9, [in(R), hPass(R), con(R, R1), hPass(R1)], [in(R1)]).
action(gotoHPVP(R, R1), 0.9, [in(R), hPass(R), con(R, R1), vPass(R1)], [in(R1)]).
action(gotoHPEE(R, R1), 0.9, [in(R), hPass(R), con(R, R1), eExit(R1)], [in(R1)]).
action(gotoHPM(R, R1),  0.9, [in(R), hPass(R), con(R, R1), main(R1)],  [in(R1)]).
action(gotoVPLC(R, R1), 0.9, [in(R), vPass(R), con(R, R1), lowestconnected(R, R1)], [in(R1)]).
action(gotoVPHP(R, R1), 0.9, [in(R), vPass(R), con(R, R1), hPass(R1)], [in(R1)]).
action(gotoVPVP(R, R1), 0.9, [in(R), vPass(R), con(R, R1), vPass(R1)], [in(R1)]).
action(gotoVPR(R, R1),  0.9, [in(R), vPass(R), con(R, R1), ro(R1)],    [in(R1)]).
action(gotoVPEE(R, R1), 0.9, [in(R), vPass(R), con(R, R1), eExit(R1)], [in(R1)]).
action(gotoEER(R, R1),  0.9, [in(R), eExit(R), con(R, R1), ro(R1)],    [in(R1)]).
action(gotoEEHP(R, R1), 0.9, [in(R), eExit(R), con(R, R1), hPass(R1)], [in(R1)]).
action(gotoEEVP(R, R1), 0.9, [in(R), eExit(R), con(R, R1), vPass(R1)], [in(R1)]).
action(gotoEEM(R, R1),  0.9, [in(R), eExit(R), con(R, R1), main(R1)],  [in(R1)]).

% Reward 10 on entering the entrance hall; every other state is worth 0.
value_rule(10, [in(R), main(R)]).
value_rule(0, []).

% Reaching the entrance hall ends the episode.
absorbing([in(R), main(R)]).

% The robot is in exactly one place.
constraint([in(R), in(R1)]).

% Every place can be a start.
initial([in(P)]) :- place(P).

% lowest_floor(P, F): F is the lowest floor P is on (0 when none is declared).
lowest_floor(P, F) :-
    (   floor(P, _)
    ->  aggregate_all(min(X), floor(P, X), F)
    ;   F = 0
    ).

% lowestconnected(R, R1): R1 is behind a door of R and lies on the lowest
% floor of all places behind R's doors, strictly below R's top floor.  From
% a staircase this is the way down; on the ground floor it is the entrance
% hall or the ground-floor corridor next to the stairs.
% (The cheap test F1 < Top comes before the loop over R's other doors.)
lowestconnected(R, R1) :-
    con(R, R1),
    lowest_floor(R1, F1),
    aggregate_all(max(X), ( floor(R, X) ; X = 0 ), Top),
    F1 < Top,
    \+ ( con(R, R2), lowest_floor(R2, F2), F2 < F1 ).
lowestconnected(R, R1) :-
    con(R, R1),
    main(R1).
