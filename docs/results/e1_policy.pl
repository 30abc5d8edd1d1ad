:- module(policy_e1_policy, [policy_action/2, policy_explain/3, policy_leaf/2, policy_rule/2, policy_classes/1, policy_check_state/1]).
% relnav navigation policy: a relational decision tree learned from optimal traces.
% 47 examples, 6 nodes (11 literals), training accuracy 0.936170212765957.
%
% Use it from SWI-Prolog: the file is the module policy_e1_policy.
%   ?- use_module('e1_policy.pl').
%   ?- policy_action([in(r5), ro(r5), con(r5, r4), hPass(r4)], A).
%   A = gotoRHP(r5, r4).
% To use several policies in one session, load each without importing and
% qualify the calls with the module names:
%   ?- use_module('a.pl', []), use_module('b.pl', []).
%   ?- policy_a:policy_action(S, A), policy_b:policy_action(S, B).
% (relnav itself reads the file as data with its safe reader, which accepts this
% leading module/2 directive and no other directive.)
%
% The state: a list of ground facts, the robot's local view (relnav's
% navigation executor builds it at every step):
%   in(P)         the place P the robot is in (exactly one such fact);
%   Label(Q)      one label fact per place seen: P and each neighbour, e.g.
%                 ro(Q) room, hPass(Q) horizontal passage, vPass(Q) vertical
%                 passage, eExit(Q) emergency exit, main(Q) entrance hall;
%   con(P, N)     one per neighbour N: a door from the robot's place P to N
%                 (always from P: con(N, P) is an error, not a silent failure);
%   floor(Q, F)   optional: place Q is on floor F (an integer), for P and
%                 the neighbours; places without one count as floor 0.
% Labels this policy tests: eExit/1, hPass/1, main/1, ro/1, vPass/1.
%
% The predicates (exported):
%   policy_action(+State, -Action) is nondet
%       An action the policy proposes in State: deterministic when there is
%       one, the equally good alternatives on backtracking (in standard order)
%       when there are several; fails when the clause that fires proposes none.
%   policy_explain(+State, ?Action, -Rule) is nondet
%       As policy_action/2, with Rule = policy_rule(N, Text): the clause of the
%       decision list below that fired, N its number, Text its ACE form.
%   policy_leaf(+State, -N) is semidet
%       N is the number of the clause that fires in State (no state check).
%   policy_rule(?N, ?Text) is nondet
%       The clauses of the decision list, numbered from 1.
%   policy_classes(-Actions) is det
%       The action names the policy was learned over.
%   policy_check_state(+State) is det
%       Throws type_error(list, State), instantiation_error, or a domain_error
%       (policy_state: not exactly one in/1 fact; con_from(P): a con/2 fact
%       that does not start at the robot's place P) unless State has the form
%       above.  policy_action/2 and policy_explain/3 call it first.
%
% Compact notation of the tree:
%   in(A),ro(A) ?
%   +--yes: con(A,B),hPass(B) ?
%   |       +--yes: [gotoRHP(A,B)] [26.0/26.0]
%   |       +--no:  [gotoRM(A,_)] [1.0/1.0]
%   +--no:  in(C),hPass(C) ?
%           +--yes: lowestconnected(C,D) ?
%           |       +--yes: con(C,E),main(E) ?
%           |       |       +--yes: [gotoHPM(C,D)] [2.0/2.0]
%           |       |       +--no:  [gotoHPVP(C,D)] [6.0/6.0]
%           |       +--no:  [gotoHPHP(C,_)] [2.0/2.0]
%           +--no:  in(F),vPass(F) ?
%                   +--yes: [gotoVPLC(F,_)] [4.0/6.0]
%                   +--no:  [gotoEEHP(_,_)] [3.0/4.0]
%
% Equivalent prolog program (ACE's notation):
%   class([gotoRHP(A,B)]) :- in(A),ro(A),con(A,B),hPass(B), !.
%   % 26.0/26.0=1.0.
%   class([gotoRM(A,_)]) :- in(A),ro(A), !.
%   % 1.0/1.0=1.0.
%   class([gotoHPM(C,D)]) :- in(C),hPass(C),lowestconnected(C,D),con(C,E),main(E), !.
%   % 2.0/2.0=1.0.
%   class([gotoHPVP(C,D)]) :- in(C),hPass(C),lowestconnected(C,D), !.
%   % 6.0/6.0=1.0.
%   class([gotoHPHP(C,_)]) :- in(C),hPass(C), !.
%   % 2.0/2.0=1.0.
%   class([gotoVPLC(F,_)]) :- in(F),vPass(F), !.
%   % 4.0/6.0=0.666666666666667.
%   class([gotoEEHP(_,_)]).
%   % 3.0/4.0=0.75.
%

policy_classes([gotoRHP, gotoRM, gotoHPHP, gotoHPVP, gotoHPM, gotoVPLC, gotoVPHP, gotoEEHP, gotoEEVP]).
policy_rule(1, 'gotoRHP(A,B) :- in(A),ro(A),con(A,B),hPass(B)').
policy_rule(2, 'gotoRM(A,_) :- in(A),ro(A)').
policy_rule(3, 'gotoHPM(C,D) :- in(C),hPass(C),lowestconnected(C,D),con(C,E),main(E)').
policy_rule(4, 'gotoHPVP(C,D) :- in(C),hPass(C),lowestconnected(C,D)').
policy_rule(5, 'gotoHPHP(C,_) :- in(C),hPass(C)').
policy_rule(6, 'gotoVPLC(F,_) :- in(F),vPass(F)').
policy_rule(7, 'gotoEEHP(_,_)').

% All distinct ground actions the fired leaf proposes (equally good alternatives).
policy_action(S, A) :- policy_explain(S, A, _).
policy_explain(S, A, policy_rule(L, T)) :- policy_check_state(S), policy_leaf(S, L), policy_rule(L, T), findall(X, leaf_action(S, L, X), Xs), sort(Xs, Ys), policy_member(A, Ys).

% The state check (see the header); lookups by policy_member/2, which leaves no
% choice point after the last element (as library(lists) member/2).
policy_check_state(S) :- (is_list(S)->true;throw(error(type_error(list, S), context(policy_check_state/1, _)))), (ground(S)->true;throw(error(instantiation_error, context(policy_check_state/1, 'a state is a list of ground facts')))), findall(P, policy_member(in(P), S), Ps), (Ps=[P]->true;throw(error(domain_error(policy_state, S), context(policy_check_state/1, 'a state has exactly one in(Place) fact')))), forall(policy_member(con(X, Y), S), (X==P->true;throw(error(domain_error(con_from(P), con(X, Y)), context(policy_check_state/1, 'con(P, N) goes from the robot''s place P, in(P), to a neighbour N'))))).
policy_member(X, [Y|T]) :- policy_member_(T, X, Y).
policy_member_(_, X, X).
policy_member_([Y|T], X, _) :- policy_member_(T, X, Y).

% The decision list: the first clause whose path holds gives the leaf.
policy_leaf(Ex, 1) :- in(Ex, A), ro(Ex, A), con(Ex, A, B), hPass(Ex, B), !.
% 26.0/26.0=1.0.
policy_leaf(Ex, 2) :- in(Ex, A), ro(Ex, A), !.
% 1.0/1.0=1.0.
policy_leaf(Ex, 3) :- in(Ex, C), hPass(Ex, C), lowestconnected(Ex, C, _), con(Ex, C, E), main(Ex, E), !.
% 2.0/2.0=1.0.
policy_leaf(Ex, 4) :- in(Ex, C), hPass(Ex, C), lowestconnected(Ex, C, _), !.
% 6.0/6.0=1.0.
policy_leaf(Ex, 5) :- in(Ex, C), hPass(Ex, C), !.
% 2.0/2.0=1.0.
policy_leaf(Ex, 6) :- in(Ex, F), vPass(Ex, F), !.
% 4.0/6.0=0.666666666666667.
policy_leaf(_, 7).
% 3.0/4.0=0.75.

% The ground instances of each leaf's action: path bindings + the action's precondition.
leaf_action(Ex, 1, gotoRHP(A, B)) :- in(Ex, A), ro(Ex, A), con(Ex, A, B), hPass(Ex, B), A\==B.
leaf_action(Ex, 2, gotoRM(A, X1)) :- in(Ex, A), ro(Ex, A), con(Ex, A, X1), main(Ex, X1), A\==X1.
leaf_action(Ex, 3, gotoHPM(C, D)) :- in(Ex, C), hPass(Ex, C), lowestconnected(Ex, C, D), con(Ex, C, E), main(Ex, E), con(Ex, C, D), main(Ex, D), C\==D.
leaf_action(Ex, 4, gotoHPVP(C, D)) :- in(Ex, C), hPass(Ex, C), lowestconnected(Ex, C, D), con(Ex, C, D), vPass(Ex, D), C\==D.
leaf_action(Ex, 5, gotoHPHP(C, X1)) :- in(Ex, C), hPass(Ex, C), con(Ex, C, X1), hPass(Ex, X1), C\==X1.
leaf_action(Ex, 6, gotoVPLC(F, X1)) :- in(Ex, F), vPass(Ex, F), con(Ex, F, X1), lowestconnected(Ex, F, X1), F\==X1.
leaf_action(Ex, 7, gotoEEHP(X0, X1)) :- in(Ex, X0), eExit(Ex, X0), con(Ex, X0, X1), hPass(Ex, X1), X0\==X1.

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
