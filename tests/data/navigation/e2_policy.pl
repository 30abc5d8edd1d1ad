% relnav navigation policy: a relational decision tree learned from optimal traces.
% Query: ?- policy_action(State, Action).  State = the facts of a local interpretation,
% e.g. ?- policy_action([in(r5), ro(r5), con(r5, r4), hPass(r4)], A).
% 45 examples, 5 nodes (9 literals), training accuracy 0.977777777777778.
%
% Compact notation of the tree:
%   in(A),ro(A) ?
%   +--yes: [gotoRHP(A,_)] [29.0/29.0]
%   +--no:  in(B),hPass(B) ?
%           +--yes: lowestconnected(B,C) ?
%           |       +--yes: con(B,D),main(D) ?
%           |       |       +--yes: [gotoHPM(B,C)] [2.0/2.0]
%           |       |       +--no:  [gotoHPVP(B,C)] [1.0/1.0]
%           |       +--no:  [gotoHPHP(B,_)] [8.0/8.0]
%           +--no:  in(E),vPass(E) ?
%                   +--yes: [gotoVPLC(E,_)] [1.0/2.0]
%                   +--no:  [gotoEEHP(_,_)] [3.0/3.0]
%
% Equivalent prolog program (ACE's notation):
%   class([gotoRHP(A,_)]) :- in(A),ro(A), !.
%   % 29.0/29.0=1.0.
%   class([gotoHPM(B,C)]) :- in(B),hPass(B),lowestconnected(B,C),con(B,D),main(D), !.
%   % 2.0/2.0=1.0.
%   class([gotoHPVP(B,C)]) :- in(B),hPass(B),lowestconnected(B,C), !.
%   % 1.0/1.0=1.0.
%   class([gotoHPHP(B,_)]) :- in(B),hPass(B), !.
%   % 8.0/8.0=1.0.
%   class([gotoVPLC(E,_)]) :- in(E),vPass(E), !.
%   % 1.0/2.0=0.5.
%   class([gotoEEHP(_,_)]).
%   % 3.0/3.0=1.0.
%

policy_classes([gotoRHP, gotoHPHP, gotoHPVP, gotoHPM, gotoVPLC, gotoVPHP, gotoEEHP]).
policy_rule(1, 'gotoRHP(A,_) :- in(A),ro(A)').
policy_rule(2, 'gotoHPM(B,C) :- in(B),hPass(B),lowestconnected(B,C),con(B,D),main(D)').
policy_rule(3, 'gotoHPVP(B,C) :- in(B),hPass(B),lowestconnected(B,C)').
policy_rule(4, 'gotoHPHP(B,_) :- in(B),hPass(B)').
policy_rule(5, 'gotoVPLC(E,_) :- in(E),vPass(E)').
policy_rule(6, 'gotoEEHP(_,_)').

% All distinct ground actions the fired leaf proposes (equally good alternatives).
policy_action(S, A) :- policy_leaf(S, L), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), tilde_fact(A, Ys).

% The decision list: the first clause whose path holds gives the leaf.
policy_leaf(Ex, 1) :- in(Ex, A), ro(Ex, A), !.
% 29.0/29.0=1.0.
policy_leaf(Ex, 2) :- in(Ex, B), hPass(Ex, B), lowestconnected(Ex, B, _), con(Ex, B, D), main(Ex, D), !.
% 2.0/2.0=1.0.
policy_leaf(Ex, 3) :- in(Ex, B), hPass(Ex, B), lowestconnected(Ex, B, _), !.
% 1.0/1.0=1.0.
policy_leaf(Ex, 4) :- in(Ex, B), hPass(Ex, B), !.
% 8.0/8.0=1.0.
policy_leaf(Ex, 5) :- in(Ex, E), vPass(Ex, E), !.
% 1.0/2.0=0.5.
policy_leaf(_, 6).
% 3.0/3.0=1.0.

% The ground instances of each leaf's action: path bindings + the action's precondition.
leaf_action(Ex, 1, gotoRHP(A, X1)) :- in(Ex, A), ro(Ex, A), con(Ex, A, X1), hPass(Ex, X1), A\==X1.
leaf_action(Ex, 2, gotoHPM(B, C)) :- in(Ex, B), hPass(Ex, B), lowestconnected(Ex, B, C), con(Ex, B, D), main(Ex, D), con(Ex, B, C), main(Ex, C), B\==C.
leaf_action(Ex, 3, gotoHPVP(B, C)) :- in(Ex, B), hPass(Ex, B), lowestconnected(Ex, B, C), con(Ex, B, C), vPass(Ex, C), B\==C.
leaf_action(Ex, 4, gotoHPHP(B, X1)) :- in(Ex, B), hPass(Ex, B), con(Ex, B, X1), hPass(Ex, X1), B\==X1.
leaf_action(Ex, 5, gotoVPLC(E, X1)) :- in(Ex, E), vPass(Ex, E), con(Ex, E, X1), lowestconnected(Ex, E, X1), E\==X1.
leaf_action(Ex, 6, gotoEEHP(X0, X1)) :- in(Ex, X0), eExit(Ex, X0), con(Ex, X0, X1), hPass(Ex, X1), X0\==X1.

% Facts of the example (looked up in the list Ex) and background knowledge.
con(Ex, X1, X2) :- tilde_fact(con(X1, X2), Ex).
eExit(Ex, X1) :- tilde_fact(eExit(X1), Ex).
floor(Ex, X1, X2) :- tilde_fact(floor(X1, X2), Ex).
hPass(Ex, X1) :- tilde_fact(hPass(X1), Ex).
in(Ex, X1) :- tilde_fact(in(X1), Ex).
main(Ex, X1) :- tilde_fact(main(X1), Ex).
ro(Ex, X1) :- tilde_fact(ro(X1), Ex).
vPass(Ex, X1) :- tilde_fact(vPass(X1), Ex).
lowest_floor(Ex, A, B) :- (floor(Ex, A, _)->aggregate_all(min(C), floor(Ex, A, C), B);B=0).
lowestconnected(Ex, A, B) :- con(Ex, A, B), lowest_floor(Ex, B, C), aggregate_all(max(D), (floor(Ex, A, D);D=0), E), C<E, \+ (con(Ex, A, F), lowest_floor(Ex, F, G), G<C).
lowestconnected(Ex, A, B) :- con(Ex, A, B), main(Ex, B).

% Looking up a fact in a list of facts (member/2, without library dependence);
% relnav's policy_decide/4 may instead assert a state's facts as tilde_state_fact/2
% and pass '$relnav_state', so that lookups use Prolog's clause indexing.
tilde_fact(F, [F|_]).
tilde_fact(F, [_|T]) :- tilde_fact(F, T).
tilde_fact(F, '$relnav_state') :- tilde_state_fact('$relnav_state', F).
tilde_state_fact('$none', '$none').
tilde_key([F|_], K) :- arg(1, F, K).
tilde_key([], _).
