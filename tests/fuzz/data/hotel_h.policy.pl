% relnav navigation policy: a relational decision tree learned from optimal traces.
% Query: ?- policy_action(State, Action).  State = the facts of a local interpretation,
% e.g. ?- policy_action([in(r5), ro(r5), con(r5, r4), hPass(r4)], A).
% 6 examples, 3 nodes (6 literals), training accuracy 1.0.
%
% Compact notation of the tree:
%   in(A),hPass(A) ?
%   +--yes: [gotoHPVP(A,_)] [2.0/2.0]
%   +--no:  in(B),vPass(B) ?
%           +--yes: [gotoVPLC(B,_)] [2.0/2.0]
%           +--no:  in(C),ro(C) ?
%                   +--yes: [gotoRHP(C,_)] [1.0/1.0]
%                   +--no:  [gotoEEVP(_,_)] [1.0/1.0]
%
% Equivalent prolog program (ACE's notation):
%   class([gotoHPVP(A,_)]) :- in(A),hPass(A), !.
%   % 2.0/2.0=1.0.
%   class([gotoVPLC(B,_)]) :- in(B),vPass(B), !.
%   % 2.0/2.0=1.0.
%   class([gotoRHP(C,_)]) :- in(C),ro(C), !.
%   % 1.0/1.0=1.0.
%   class([gotoEEVP(_,_)]).
%   % 1.0/1.0=1.0.
%

policy_classes([gotoRHP, gotoHPVP, gotoVPLC, gotoEEVP]).
policy_rule(1, 'gotoHPVP(A,_) :- in(A),hPass(A)').
policy_rule(2, 'gotoVPLC(B,_) :- in(B),vPass(B)').
policy_rule(3, 'gotoRHP(C,_) :- in(C),ro(C)').
policy_rule(4, 'gotoEEVP(_,_)').

% All distinct ground actions the fired leaf proposes (equally good alternatives).
policy_action(S, A) :- policy_leaf(S, L), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), tilde_fact(A, Ys).

% The decision list: the first clause whose path holds gives the leaf.
policy_leaf(Ex, 1) :- in(Ex, A), hPass(Ex, A), !.
% 2.0/2.0=1.0.
policy_leaf(Ex, 2) :- in(Ex, B), vPass(Ex, B), !.
% 2.0/2.0=1.0.
policy_leaf(Ex, 3) :- in(Ex, C), ro(Ex, C), !.
% 1.0/1.0=1.0.
policy_leaf(_, 4).
% 1.0/1.0=1.0.

% The ground instances of each leaf's action: path bindings + the action's precondition.
leaf_action(Ex, 1, gotoHPVP(A, X1)) :- in(Ex, A), hPass(Ex, A), con(Ex, A, X1), vPass(Ex, X1), A\==X1.
leaf_action(Ex, 2, gotoVPLC(B, X1)) :- in(Ex, B), vPass(Ex, B), con(Ex, B, X1), lowestconnected(Ex, B, X1), B\==X1.
leaf_action(Ex, 3, gotoRHP(C, X1)) :- in(Ex, C), ro(Ex, C), con(Ex, C, X1), hPass(Ex, X1), C\==X1.
leaf_action(Ex, 4, gotoEEVP(X0, X1)) :- in(Ex, X0), eExit(Ex, X0), con(Ex, X0, X1), vPass(Ex, X1), X0\==X1.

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
