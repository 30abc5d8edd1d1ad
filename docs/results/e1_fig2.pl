% The relational decision tree of Cocora et al. (2006), Fig. 2, as a policy program.
%   in(R),ro(R) ?
%   +--yes: con(R,R1),hPass(R1) ?
%   |       +--yes: [gotoRHP(R,R1)]
%   |       +--no:  [gotoRR(R,_)]
%   +--no:  vPass(R) ?                (read: in(R),vPass(R))
%           +--yes: lowestconnected(R,R1) ?
%           |       +--yes: [gotoVPLC(R,R1)]
%           |       +--no:  [gotoVPHP(R,_)]
%           +--no:  [gotoHPVP(R,_)]
policy_classes([gotoRHP, gotoRR, gotoVPLC, gotoVPHP, gotoHPVP]).
policy_rule(1, 'gotoRHP(R,R1) :- in(R),ro(R),con(R,R1),hPass(R1)').
policy_rule(2, 'gotoRR(R,_) :- in(R),ro(R)').
policy_rule(3, 'gotoVPLC(R,R1) :- in(R),vPass(R),lowestconnected(R,R1)').
policy_rule(4, 'gotoVPHP(R,_) :- in(R),vPass(R)').
policy_rule(5, 'gotoHPVP(_,_)').
policy_action(S, A) :- policy_leaf(S, L), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), tilde_fact(A, Ys).
policy_leaf(S, 1) :- in(S, R), ro(S, R), con(S, R, R1), hPass(S, R1), !.
policy_leaf(S, 2) :- in(S, R), ro(S, R), !.
policy_leaf(S, 3) :- in(S, R), vPass(S, R), lowestconnected(S, R, _), !.
policy_leaf(S, 4) :- in(S, R), vPass(S, R), !.
policy_leaf(_, 5).
leaf_action(S, 1, gotoRHP(R, R1)) :- in(S, R), ro(S, R), con(S, R, R1), hPass(S, R1), R\==R1.
leaf_action(S, 2, gotoRR(R, R1)) :- in(S, R), ro(S, R), con(S, R, R1), ro(S, R1), R\==R1.
leaf_action(S, 3, gotoVPLC(R, R1)) :- in(S, R), vPass(S, R), lowestconnected(S, R, R1), con(S, R, R1), R\==R1.
leaf_action(S, 4, gotoVPHP(R, R1)) :- in(S, R), vPass(S, R), con(S, R, R1), hPass(S, R1), R\==R1.
leaf_action(S, 5, gotoHPVP(R, R1)) :- in(S, R), hPass(S, R), con(S, R, R1), vPass(S, R1), R\==R1.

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
