:- module(relnav_tr,
          [ tr_step/5,                  % +ProgModule, +BeliefModule, +Root, +MaxDepth, -Path
            tr_tick/8,                  % +PM, +BM, +Names, +Values, +Atoms, +Root, +MaxDepth, -Path
            tr_observed/2,              % +PM, -Observed
            tr_clear_beliefs/1,         % +BeliefModule
            tr_holds/3,                 % +ProgModule, +Source, :Condition
            tr_first_rule/5,            % +ProgModule, +Source, +Call, -Index, -Action
            tr_actions/5,               % +ProgModule, +Source, +Call, -Index, -Actions
            tr_check_regression/4,      % +ProgModule, +ModelModule, +Root, -Violations
            tr_check_complete/4,        % +ProgModule, +ModelModule, +Root, -Uncovered
            tr_model_states/3           % +ModelModule, +Mode, -States
          ]).
/** <module> Teleo-reactive programs: evaluation of conditions and analysis

A T-R program lives in a *program module* as facts (see relnav/tr/program.py
for the file format):

    tr_program(Head).                    % Head: Name or Name(Param, ...)
    tr_rule(Head, Index, Condition, Action).
    tr_features(Name, [Feature, ...]).   % optional, for nn/2 conditions
    tr_proto(Name, Rank, [Number, ...]). % optional, for nn/2 conditions
    tr_define(Head, Body).               % optional: a defined (background) predicate

Rules must be stored in increasing Index order.  An Action is `nil`,
`durative(A)`, `ballistic(A)` or `call(SubHead)`.

A *condition* is evaluated by a small meta-interpreter, never by call/1 on
user text: control (`,`, `;`, `->`, `\+`, `true`, `fail`), comparison and
arithmetic (`<`, `>`, `=<`, `>=`, `=:=`, `=\=`, `is`), unification
(`=`, `\=`, `==`, `\==`), `member/2`, `between/3`, the nearest-neighbour test
`nn(Name, Rank)`, `aggregate_all(Spec, Goal, Result)` (Spec `count`, `sum(E)`,
`max(E)`, `min(E)`, `bag(E)`, `set(E)`; Goal a condition), *defined atoms* and
*belief atoms*.  An atom whose predicate has `tr_define/2` facts in the program
module is *defined*: it holds when the body of one of its definitions holds (the
body is again a condition, so background knowledge such as `lowestconnected/2`
of a learned navigation tree is interpreted, never called).  Any other atom is a
belief atom, true when it is a fact of the source: `module(BeliefModule)`
(only the dynamic predicates defined in it are ever called; a module-qualified
atom is a domain error), `state(List)` (a list of ground facts, used by the analysis) or
`tick(BM, Values, Atoms)` (the numeric and boolean percepts of one tick, see
tr_tick/8).

The analysis reads an *action model* from a model module, either
propositional (states are enumerated as subsets of the fluents):

    fluent(F).                    % the propositional/ground facts of a state
    constraint(Condition).        % every valid state satisfies each constraint
    init(ListOfFacts).            % optional: initial states (for reachability)
    action(Name, Pre, Add, Del).  % one conditional effect of action Name

Applying action A in state S: every action(A, Pre, Add, Del) clause whose Pre
(a condition, as above) holds in S contributes its effects; the successor is
(S \ union of Del) + union of Add.  A is inapplicable in S when no clause
applies.

or *explicit* (for relational domains, e.g. a building's places):

    state(Id, ListOfFacts).       % every valid state, by name
    next(Id, Action, Id1).        % ground Action leads from state Id to state Id1
    init(ListOfFacts).            % optional, as above

An explicit model has exactly the listed states; A is inapplicable in S when
no next/3 fact applies (and unchecked when no next/3 fact has an action of its
name and arity); when several apply, every successor must pass the check.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(ordsets)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).

%!  tr_step(+PM, +BM, +Root, +MaxDepth, -Path) is det.
%
%   One tick of evaluation of the T-R program call Root against the beliefs in
%   module BM: descend from Root, taking in each program the first rule whose
%   condition holds and, when its action is call(Sub), continuing in Sub (with
%   the bindings of the condition).  Path is the list of
%   `step(Call, Index, Action)` from Root down; it ends with the primitive
%   action, or with `no_rule(Call)` (no condition of Call holds),
%   `cycle(Call)` (Call is already on the path) or `too_deep(Call)`.

tr_step(PM, BM, Root, MaxDepth, Path) :-
    must_be(atom, PM),
    must_be(atom, BM),
    nb_setval(relnav_tr_nn, []),
    descend(PM, module(BM), Root, [], MaxDepth, Path).

descend(PM, Src, Call, Seen, Depth, Path) :-
    (   member(S, Seen), S =@= Call
    ->  Path = [cycle(Call)]
    ;   Depth =< 0
    ->  Path = [too_deep(Call)]
    ;   tr_first_rule(PM, Src, Call, I, Action)
    ->  (   Action = call(Sub)
        ->  Path = [step(Call, I, Action)|Rest],
            D1 is Depth - 1,
            descend(PM, Src, Sub, [Call|Seen], D1, Rest)
        ;   Path = [step(Call, I, Action)]
        )
    ;   Path = [no_rule(Call)]
    ).

%!  tr_tick(+PM, +BM, +Names, +Values, +Atoms, +Root, +MaxDepth, -Path) is det.
%
%   The interpreter's fast path: tr_step/5 with the beliefs `val(Name,
%   Value)` for the paired lists Names/Values (Values may also be a compound
%   `v(Value, ...)`) and the atoms in Atoms (true boolean percepts), and no
%   others.  Names = `same` reuses the previous
%   tick's names for BM.  The beliefs are not asserted: they are the source
%   `tick(BM, Values, Atoms)` (Values as one term, looked up through the
%   names' index), so a tick costs no database changes.  tr_clear_beliefs/1
%   forgets the stored names.

:- dynamic tick_index/3.            % tick_index(BM, Name, ArgumentIndex)

tr_tick(PM, BM, Names, Values, Atoms, Root, MaxDepth, Path) :-
    must_be(atom, BM),
    (   Names == same
    ->  true
    ;   must_be(list, Names),
        retractall(tick_index(BM, _, _)),
        forall(nth1(I, Names, N), assertz(tick_index(BM, N, I)))
    ),
    must_be(list, Atoms),
    (   compound(Values), \+ is_list(Values)
    ->  VT = Values
    ;   VT =.. [v|Values]
    ),
    nb_setval(relnav_tr_nn, []),
    descend(PM, tick(BM, VT, Atoms), Root, [], MaxDepth, Path).

%!  tr_clear_beliefs(+BM) is det.
%
%   Forget the names stored by tr_tick/8 for BM.

tr_clear_beliefs(BM) :-
    retractall(tick_index(BM, _, _)).

%!  tr_observed(+PM, -Observed) is det.
%
%   The percepts the programs of PM can observe: `obs(ValNames, AtomNames)`
%   when every condition (and every definition it uses, and every feature of
%   an nn/2 test) reads beliefs only as `val(Name, _)` with Name an atom
%   (a definition is read with the arguments of each call of it), or as
%   atoms; `all` otherwise (a `val(X, _)` with X unbound at load time, a
%   compound belief, a variable goal).  A tick's other percepts cannot change
%   which rule is active, so the interpreter need not send them.

tr_observed(PM, Observed) :-
    findall(C, PM:tr_rule(_, _, C, _), Cs),
    catch(( foldl(observe(PM), Cs, o([], [], []), o(Vs0, As0, _)),
            sort(Vs0, Vs), sort(As0, As),
            Observed = obs(Vs, As) ),
          relnav_observe_all,
          Observed = all).

observe(_, G, O, O) :- var(G), !, throw(relnav_observe_all).
observe(PM, (A, B), O0, O) :- !, observe(PM, A, O0, O1), observe(PM, B, O1, O).
observe(PM, (A ; B), O0, O) :- !, observe(PM, A, O0, O1), observe(PM, B, O1, O).
observe(PM, (A -> B), O0, O) :- !, observe(PM, A, O0, O1), observe(PM, B, O1, O).
observe(PM, \+ A, O0, O) :- !, observe(PM, A, O0, O).
observe(PM, not(A), O0, O) :- !, observe(PM, A, O0, O).
observe(PM, aggregate_all(_, G, _), O0, O) :- !, observe(PM, G, O0, O).
observe(PM, nn(Name, _), o(Vs, As, Ds), O) :- !,
    (   atom(Name) -> true ; throw(relnav_observe_all) ),
    findall(F, ( PM:tr_features(Name, Fs), member(F, Fs) ), Fs1),
    (   forall(member(F, Fs1), atom(F)) -> true ; throw(relnav_observe_all) ),
    append(Fs1, Vs, Vs1), append(Fs1, As, As1),
    O = o(Vs1, As1, Ds).
observe(_, G, O, O) :- builtin_condition(G), !.
observe(PM, G, o(Vs, As, Ds), O) :-
    callable(G),
    current_predicate(PM:tr_define/2),
    functor(G, N, A), functor(H, N, A),
    PM:tr_define(H, _),
    !,
    copy_term(G, G1),
    (   member(D, Ds), D =@= G1
    ->  O = o(Vs, As, Ds)
    ;   length(Ds, ND), ND > 200        % a definition that keeps calling new instances
    ->  throw(relnav_observe_all)
    ;   findall(B, PM:tr_define(G1, B), Bs),
        foldl(observe(PM), Bs, o(Vs, As, [G1|Ds]), O)
    ).
observe(_, val(N, _), o(Vs, As, Ds), o([N|Vs], As, Ds)) :- atom(N), !.
observe(_, G, o(Vs, As, Ds), o(Vs, [G|As], Ds)) :- atom(G), !.
observe(_, _, _, _) :- throw(relnav_observe_all).

builtin_condition(G) :-
    memberchk(G, [true, fail, false]), !.
builtin_condition(G) :-
    compound(G),
    functor(G, N, A),
    memberchk(N/A, [(<)/2, (>)/2, (=<)/2, (>=)/2, (=:=)/2, (=\=)/2, (is)/2, (=)/2, (\=)/2,
                    (==)/2, (\==)/2, member/2, between/3]).

%!  tr_first_rule(+PM, +Source, +Call, -Index, -Action) is semidet.
%
%   Index and Action of the first rule of program Call whose condition holds
%   in Source; the condition's bindings are applied to Action.

tr_first_rule(PM, Src, Call, I, Action) :-
    PM:tr_rule(Call, I, Cond, Action0),
    tr_holds(PM, Src, Cond),
    !,
    Action = Action0.

%!  tr_holds(+PM, +Source, +Condition) is nondet.
%
%   Condition holds in Source (see the module documentation).

tr_holds(_, _, V) :- var(V), !, instantiation_error(V).
tr_holds(_, _, true) :- !.
tr_holds(_, _, fail) :- !, fail.
tr_holds(_, _, false) :- !, fail.
tr_holds(PM, S, (A, B)) :- !, tr_holds(PM, S, A), tr_holds(PM, S, B).
tr_holds(PM, S, (C -> T ; E)) :- !,
    (   tr_holds(PM, S, C) -> tr_holds(PM, S, T) ; tr_holds(PM, S, E) ).
tr_holds(PM, S, (A ; B)) :- !, ( tr_holds(PM, S, A) ; tr_holds(PM, S, B) ).
tr_holds(PM, S, (C -> T)) :- !, ( tr_holds(PM, S, C) -> tr_holds(PM, S, T) ).
tr_holds(PM, S, \+ A) :- !, \+ tr_holds(PM, S, A).
tr_holds(PM, S, not(A)) :- !, \+ tr_holds(PM, S, A).
tr_holds(_, _, X < Y) :- !, X < Y.
tr_holds(_, _, X > Y) :- !, X > Y.
tr_holds(_, _, X =< Y) :- !, X =< Y.
tr_holds(_, _, X >= Y) :- !, X >= Y.
tr_holds(_, _, X =:= Y) :- !, X =:= Y.
tr_holds(_, _, X =\= Y) :- !, X =\= Y.
tr_holds(_, _, X is Y) :- !, X is Y.
tr_holds(_, _, X = Y) :- !, X = Y.
tr_holds(_, _, X \= Y) :- !, X \= Y.
tr_holds(_, _, X == Y) :- !, X == Y.
tr_holds(_, _, X \== Y) :- !, X \== Y.
tr_holds(_, _, member(X, L)) :- !, member(X, L).
tr_holds(_, _, between(L, H, X)) :- !, between(L, H, X).
tr_holds(PM, S, nn(Name, Rank)) :- !, nearest(PM, S, Name, Rank0), Rank = Rank0.
tr_holds(PM, S, aggregate_all(Spec, G, R)) :- !,
    spec_name(Spec, SN),
    must_be(oneof([count, sum, max, min, bag, set]), SN),
    aggregate_all(Spec, tr_holds(PM, S, G), R).
tr_holds(PM, S, G) :-
    callable(G),
    current_predicate(PM:tr_define/2),
    functor(G, N, A), functor(H, N, A),
    PM:tr_define(H, _),
    !,
    PM:tr_define(G, Body),
    tr_holds(PM, S, Body).
tr_holds(_, S, G) :- belief(S, G).

spec_name(Spec, N) :-
    (   atom(Spec) -> N = Spec
    ;   compound(Spec), functor(Spec, N0, 1) -> N = N0
    ;   N = Spec
    ).

%!  tr_actions(+PM, +Source, +Call, -Index, -Actions) is semidet.
%
%   Index of the first rule of Call whose condition holds in Source and the
%   sorted set of the ground actions of every solution of that condition (the
%   equally good alternatives of a relational rule).  Fails when no rule holds.

tr_actions(PM, Src, Call, I, Actions) :-
    copy_term(Call, C0),
    tr_first_rule(PM, Src, C0, I, _),
    !,
    findall(A, ( copy_term(Call, C1), PM:tr_rule(C1, I, Cond, A),
                 tr_holds(PM, Src, Cond), ground(A) ), As),
    sort(As, Actions).

belief(tick(BM, VT, Atoms), G) :- !,
    (   G = val(N, V)
    ->  tick_index(BM, N, I),
        arg(I, VT, V)
    ;   atom(G)
    ->  memberchk(G, Atoms)
    ).
belief(module(BM), G) :- !,
    callable(G),
    (   qualified_goal(G)
    ->  domain_error(unqualified_belief, G)
    ;   true
    ),
    predicate_property(BM:G, dynamic),
    predicate_property(BM:G, implementation_module(BM)),
    BM:G.
belief(state(Facts), G) :- !, member(G, Facts).
belief(S, _) :- domain_error(tr_source, S).

% qualified_goal(+G): G is a `:`/N or `@`/N term, which would make the belief
% lookup reach another module's predicates (the loader refuses such conditions).
qualified_goal(G) :-
    compound(G),
    compound_name_arity(G, N, _),
    ( N == (:) -> true ; N == (@) ).

%   nearest(+PM, +Source, +Name, -Rank): rank of the node owning the stored
%   vector nearest (squared difference) to the current vector of features;
%   ties go to the smallest rank.  Memoised per tr_step/5 call (not for the
%   states of the analysis, which are many per call).

nearest(PM, S, Name, Rank) :-
    S \= state(_),                  % tr_step/5 and tr_tick/8 reset the memo per tick
    !,
    (   nb_current(relnav_tr_nn, Cache0) -> Cache = Cache0 ; Cache = [] ),
    (   memberchk(Name-Rank0, Cache)
    ->  Rank = Rank0
    ;   nearest_(PM, S, Name, Rank0),
        nb_setval(relnav_tr_nn, [Name-Rank0|Cache]),
        Rank = Rank0
    ).
nearest(PM, S, Name, Rank) :-
    nearest_(PM, S, Name, Rank0),
    Rank = Rank0.

nearest_(PM, S, Name, Rank) :-
    PM:tr_features(Name, Fs),
    maplist(feature_value(S), Fs, X),
    findall(D-R, ( PM:tr_proto(Name, R, P), sqdist(X, P, 0.0, D) ), DRs),
    DRs \== [],
    pairs_keys(DRs, Ds),
    min_list(Ds, Dmin),
    Lim is Dmin + 1.0e-12,
    aggregate_all(min(R1), ( member(D1-R1, DRs), D1 =< Lim ), Rank).

feature_value(S, F, V) :-
    (   belief(S, val(F, V0)) -> V = V0
    ;   belief(S, F) -> V = 1
    ;   V = 0
    ).

sqdist([], [], D, D).
sqdist([X|Xs], [P|Ps], D0, D) :- D1 is D0 + (X - P)**2, sqdist(Xs, Ps, D1, D).

% ------------------------------------------------------------------ analysis

%!  tr_model_states(+MM, +Mode, -States) is det.
%
%   States of the model in module MM, each an ordered list of fluents.  Mode
%   `all`: every subset of the fluents that satisfies every constraint.
%   Mode `reachable`: the valid states reachable from the init/1 states by
%   any action.

tr_model_states(MM, all, States) :-
    explicit(MM), !,
    findall(S, explicit_state(MM, _, S), States0),
    sort(States0, States).
tr_model_states(MM, all, States) :- !,
    findall(F, MM:fluent(F), Fs0),
    sort(Fs0, Fs),
    findall(S, ( subset_of(Fs, S0), sort(S0, S), valid(MM, S) ), States).
tr_model_states(MM, reachable, States) :- !,
    findall(S, ( MM:init(L), sort(L, S), valid(MM, S) ), Init0),
    sort(Init0, Init),
    closure(MM, Init, Init, States0),
    sort(States0, States).
tr_model_states(_, Mode, _) :- domain_error(state_mode, Mode).

subset_of([], []).
subset_of([F|Fs], [F|S]) :- subset_of(Fs, S).
subset_of([_|Fs], S) :- subset_of(Fs, S).

valid(MM, S) :- explicit(MM), !, once(explicit_state(MM, _, S)).
valid(MM, S) :- forall(MM:constraint(C), tr_holds(MM, state(S), C)).

explicit(MM) :- current_predicate(MM:state/2).
explicit_state(MM, Id, S) :- MM:state(Id, S0), sort(S0, S).

closure(_, [], Seen, Seen) :- !.
closure(MM, Frontier, Seen, All) :-
    findall(S1, ( member(S, Frontier), model_action(MM, A), apply_action(MM, A, S, S1),
                  valid(MM, S1) ), New0),
    sort(New0, New1),
    ord_subtract(New1, Seen, New),
    ord_union(Seen, New, Seen1),
    closure(MM, New, Seen1, All).

model_action(MM, A) :-
    explicit(MM), !,
    findall(A0, MM:next(_, A0, _), As0), sort(As0, As), member(A, As).
model_action(MM, A) :- findall(A0, MM:action(A0, _, _, _), As0), sort(As0, As), member(A, As).

%   apply_action(+MM, +A, +S, -S1): conditional-effects semantics (semidet), or
%   for an explicit model every listed successor (nondet).
apply_action(MM, A, S, S1) :-
    explicit(MM), !,
    explicit_state(MM, Id, S),
    MM:next(Id, A, Id1),
    explicit_state(MM, Id1, S1).
apply_action(MM, A, S, S1) :-
    findall(Add-Del, ( MM:action(A, Pre, Add, Del), tr_holds(MM, state(S), Pre) ), Effs),
    Effs \== [],
    pairs_keys_values(Effs, Adds, Dels),
    append(Adds, Add0), append(Dels, Del0),
    sort(Add0, Add), sort(Del0, Del),
    ord_subtract(S, Del, S0),
    ord_union(S0, Add, S1).

%!  tr_check_regression(+PM, +MM, +Root, -Violations) is det.
%
%   For every valid state S of the model (all states; see tr_model_states/3)
%   in which rule I of program Root is the active rule, and for every ground
%   action durative(A) or ballistic(A) of that rule's solutions in S (see
%   tr_actions/5), apply A: each successor must satisfy a condition of a
%   rule J < I.  Violations is a list of
%   `violation(I, Action, State, Reason)` with Reason `inapplicable`,
%   `invalid_successor(S1)` or `no_higher(S1, K)` (K the successor's active
%   rule index, or `none`).  Rules whose action is call(_) are reported as
%   `unchecked(I, Action)` unless the model has an action of that name.

tr_check_regression(PM, MM, Root, Violations) :-
    tr_model_states(MM, all, States),
    findall(V, ( member(S, States), regression_violation(PM, MM, Root, S, V) ), V0),
    sort(V0, Violations).

regression_violation(PM, MM, Root, S, V) :-
    tr_actions(PM, state(S), Root, I, Actions),
    member(Action, Actions),
    primitive(Action, A),
    \+ A == nil,
    (   \+ model_has_action(MM, A)
    ->  V = unchecked(I, Action)
    ;   \+ apply_action(MM, A, S, _)
    ->  V = violation(I, Action, S, inapplicable)
    ;   apply_action(MM, A, S, S1),
        (   \+ valid(MM, S1)
        ->  V = violation(I, Action, S, invalid_successor(S1))
        ;   copy_term(Root, R1),
            (   tr_first_rule(PM, state(S1), R1, K, _) -> true ; K = none ),
            (   K \== none, K < I
            ->  fail
            ;   V = violation(I, Action, S, no_higher(S1, K))
            )
        )
    ).

model_has_action(MM, A) :-            % explicit: some transition of that name/arity
    explicit(MM), !,
    (   callable(A) -> functor(A, N, Ar), functor(A1, N, Ar) ; A1 = A ),
    once(MM:next(_, A1, _)).
model_has_action(MM, A) :- once(MM:action(A, _, _, _)).

primitive(durative(A), A).
primitive(ballistic(A), A).
primitive(call(A), A).

%!  tr_check_complete(+PM, +MM, +Root, -Uncovered) is det.
%
%   Uncovered is the list of `uncovered(Mode, State)` for the valid states
%   (Mode `all`) and the reachable states (Mode `reachable`, when the model
%   has init/1 facts) in which no condition of program Root holds.

tr_check_complete(PM, MM, Root, Uncovered) :-
    findall(uncovered(Mode, S),
            ( member(Mode, [all, reachable]),
              ( Mode == reachable -> once(MM:init(_)) ; true ),
              tr_model_states(MM, Mode, States),
              member(S, States),
              copy_term(Root, R),
              \+ tr_first_rule(PM, state(S), R, _, _) ),
            Uncovered).
