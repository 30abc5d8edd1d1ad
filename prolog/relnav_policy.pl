:- module(relnav_policy,
          [ policy_decide/4,            % +Module, +State, -Leaf, -Actions
            policy_decide_all/3,        % +Module, +States, -Decisions
            policy_decide_text/3        % +Module, +StateText, -Decision
          ]).
/** <module> Applying a learned navigation policy to a state

A policy program is written by relnav.navigation.treepolicy as a Prolog module
(`:- module(policy_NAME, [policy_action/2, policy_explain/3, ...])`, usable
in plain swipl; its header documents the state format) and loaded here by the
safe reader, with the policy_module(true) option, into a data module of
relnav's own (the directive's name is ignored).  It defines:

  - policy_leaf(State, Leaf): the decision list; the first clause whose
    path holds in State gives the leaf number (a cut ends each clause);
  - leaf_action(State, Leaf, Action): every ground instance of the leaf's
    abstract action whose domain precondition holds under a binding of
    the leaf's path;
  - policy_action(State, Action): the two combined (distinct instances),
    after policy_check_state/1; policy_explain(State, Action, Rule) adds
    Rule = policy_rule(Leaf, Text), the clause that fired.

policy_decide/4 calls policy_leaf/2 and leaf_action/3 directly: the states
the executor builds are well formed, so it skips the state check.

State is the list of facts of a local interpretation, e.g.
`[in(r5), ro(r5), con(r5, r4), hPass(r4)]`.  This module answers a whole
decision in one call.  The program's code is called through
relnav_bridge:user_call/1, so an exception it raises is reported as the
program's, naming its file.
*/

:- use_module(library(error)).
:- use_module(library(apply)).

%!  policy_decide(+Module, +State:list, -Leaf:integer, -Actions:list) is det.
%
%   Leaf is the number of the clause of policy_leaf/2 that fires in State
%   (0 if none) and Actions the sorted list of distinct ground actions it
%   proposes.

policy_decide(M, State, Leaf, Actions) :-
    must_be(atom, M),
    must_be(list, State),
    (   predicate_property(M:tilde_state_fact(_, _), dynamic)
    ->  setup_call_cleanup(
            forall(member(F, State), assertz(M:tilde_state_fact('$relnav_state', F))),
            decide_in(M, '$relnav_state', Leaf, Actions),
            retractall(M:tilde_state_fact('$relnav_state', _)))
    ;   decide_in(M, State, Leaf, Actions)
    ).

% With the state's facts asserted, the program's fact lookups (tilde_fact/2 on
% '$relnav_state') use clause indexing instead of scanning the list: about
% 1.6x faster on navigation states.
decide_in(M, S, Leaf, Actions) :-
    (   relnav_bridge:user_call(M:policy_leaf(S, L))
    ->  Leaf = L,
        findall(A, relnav_bridge:user_call(M:leaf_action(S, L, A)), As),
        sort(As, Actions)
    ;   Leaf = 0,
        Actions = []
    ).

%!  policy_decide_text(+Module, +StateText:string, -Decision) is det.
%
%   Decision is d(Leaf, Actions) of policy_decide/4 for the state given as
%   the text of a ground list of facts (written by relnav's quoting
%   function).  This is the call the Python executor makes at every step,
%   through relnav_bridge:bridge_apply/5: only the state is parsed.

policy_decide_text(M, Text, d(Leaf, Actions)) :-
    term_string(State, Text),
    must_be(ground, State),
    policy_decide(M, State, Leaf, Actions).

%!  policy_decide_all(+Module, +States, -Decisions) is det.
%
%   Decisions has d(Leaf, Actions) for every state of States.

policy_decide_all(M, States, Decisions) :-
    maplist(decide(M), States, Decisions).

decide(M, S, d(L, As)) :-
    policy_decide(M, S, L, As).
