:- module(relnav_rmdp,
          [ oi_subsumes/3,              % +General, :Holds, -Subst
            oi_subsumes_state/2,        % +General, +Specific
            applicable/5,               % +Domain, +World, +State, -Action, -Outcome
            state_value/4,              % +Domain, +World, +State, -Value
            absorbing_state/3,          % +Domain, +World, +State
            consistent_state/3,         % +Domain, +World, +State
            ground_mdp/5                % +Domain, +World, +Initial, +File, -Counts
          ]).
/** <module> Relational MDPs: abstract states, OI-subsumption, abstract actions, grounding

An *abstract state* is a list of atoms (a conjunction, existentially
quantified), which may contain `X \= Y` constraints.  A *ground state* is a
sorted list of ground *fluent* atoms (for navigation: `[in(r5)]`); the static
facts of a world (labels, doors, floors, background knowledge) live in the
world's own module and are shared by all its states.

Matching is θ-subsumption under object identity (OI): a conjunction G
subsumes a state S if some substitution θ maps every atom of G to a fluent of
S or a fact of the world, such that distinct variables of G are bound to
distinct terms, none of which is a constant occurring in G.  So `con(X, Y)`
does not match `con(a, a)`.

A domain module holds the RMDP (all as data, read by relnav_read):

  - fluent(Name/Arity): predicates that belong to the changing state;
  - action(Action, P, Body, Head): abstract action `Head <-P:Action- Body`:
    if Body subsumes the state under θ, the action succeeds with probability
    P and yields (state \ fluents of Bθ) ∪ fluents of Hθ; else (1-P) the
    state is unchanged.  A world fact success_probability(Q) overrides P;
  - value_rule(C, Body): the value of a state is the maximal C of the rules
    whose Body subsumes it (a rule with Body [] matches every state);
  - absorbing(Body): states subsumed by Body end an episode;
  - constraint(Body): integrity constraint: no state may be subsumed by Body.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(pairs)).
:- use_module(library(yall)).

:- meta_predicate oi_subsumes(+, 1, -), oi_subsumes_bound(+, 1), match_atoms(+, 1, +, +).

%!  oi_subsumes(+General:list, :Holds, -Subst:list) is nondet.
%
%   Subst is a list Var=Value, one per variable of General (which stays
%   unbound), of a substitution for which
%   call(Holds, Atom) is true for every atom of General and the bindings
%   respect object identity.  Constraints `A \= B` are tested once ground.

oi_subsumes(General, Holds, Subst) :-
    term_variables(General, Vs),
    copy_term(General-Vs, G-Cs),
    oi_subsumes_bound(G, Holds),
    pair_up(Vs, Cs, Subst).

pair_up([], [], []).
pair_up([V|Vs], [C|Cs], [V=C|Ps]) :- pair_up(Vs, Cs, Ps).

%   oi_subsumes_bound(+General, :Holds): as oi_subsumes/3, binding the
%   variables of General itself.
oi_subsumes_bound(General, Holds) :-
    term_variables(General, Vs),
    conj_constants(General, Cs),
    partition([A]>>(A = (_ \= _)), General, Constraints, Atoms),
    match_atoms(Atoms, Holds, Vs, Cs),
    maplist(constraint_holds, Constraints).

match_atoms([], _, _, _).
match_atoms([A|As], Holds, Vs, Cs) :-
    call(Holds, A),
    oi_ok(Vs, Cs),
    match_atoms(As, Holds, Vs, Cs).

%   A constraint on a variable left unbound is satisfiable (the conjunction
%   is existentially quantified), hence true.
constraint_holds(X \= Y) :-
    (   ?=(X, Y) -> X \== Y ; true ).

%   oi_ok(+Vars, +Constants): bound variables are pairwise distinct and
%   differ from the constants of the conjunction.
oi_ok(Vs, Cs) :-
    include(nonvar, Vs, Bound),
    msort(Bound, Sorted),
    length(Bound, N),
    sort(Sorted, Set),
    length(Set, N),
    \+ ( member(B, Bound), memberchk(B, Cs) ).

conj_constants(G, Cs) :-
    findall(C, ( member(A, G), A \= (_ \= _), A =.. [_|Args], member(C, Args), atomic(C) ), Cs0),
    sort(Cs0, Cs).

%!  oi_subsumes_state(+General:list, +Specific:list) is semidet.
%
%   True if the conjunction General OI-subsumes the ground conjunction
%   Specific (both lists of atoms).

oi_subsumes_state(General, Specific) :-
    must_be(list, General),
    must_be(list, Specific),
    once(oi_subsumes(General, member_of(Specific), _)).

member_of(List, A) :- member(A, List).

%   A compiled model: the domain's conjunctions split once into fluent
%   atoms (matched against the state), static atoms (called in the world
%   module) and constraints, with their variables and constants.
%
%     model(Actions, ValueRules, Absorbing, Constraints, SuccessOverride)
%     Actions: act(Action, P, CQ, BodyFluents, HeadFluents)
%     CQ: cq(Vars, Consts, FluentAtoms, StaticAtoms, Constraints)

compile_model(Domain, World, model(Acts, Values, Abs, Cons, Override)) :-
    findall(act(A, P, CQ, BF, HF),
            ( Domain:action(A, P, B, H),
              compile_conj(Domain, B, CQ),
              CQ = cq(_, _, BF, _, _),
              include(is_fluent(Domain), H, HF) ),
            Acts),
    findall(C-CQ, ( Domain:value_rule(C, B), compile_conj(Domain, B, CQ) ), Values),
    findall(CQ, ( Domain:absorbing(B), compile_conj(Domain, B, CQ) ), Abs),
    findall(CQ, ( Domain:constraint(B), compile_conj(Domain, B, CQ) ), Cons),
    (   World:success_probability(P0) -> Override = just(P0) ; Override = none ).

compile_conj(Domain, Conj, cq(Vs, Cs, Fluents, Statics, Constraints)) :-
    must_be(list, Conj),
    term_variables(Conj, Vs),
    conj_constants(Conj, Cs),
    partition([A]>>(A = (_ \= _)), Conj, Constraints, Atoms),
    partition(is_fluent(Domain), Atoms, Fluents, Statics).

is_fluent(Domain, Atom) :-
    functor(Atom, N, A),
    Domain:fluent(N/A), !.

%   cq_holds(+CQ, +World, +State): the (already copied) compiled
%   conjunction OI-subsumes State, binding its variables.
cq_holds(cq(Vs, Cs, Fluents, Statics, Constraints), World, State) :-
    member_all(Fluents, State),
    call_all(Statics, World),
    oi_ok(Vs, Cs),
    maplist(constraint_holds, Constraints).

member_all([], _).
member_all([A|As], State) :- member(A, State), member_all(As, State).

call_all([], _).
call_all([A|As], World) :- World:A, call_all(As, World).

%   cq_matches(+CQ, +World, +State): semidet test; bindings are undone.
cq_matches(CQ, World, State) :-
    \+ \+ cq_holds(CQ, World, State).

%!  applicable(+Domain, +World, +State, -Action, -Outcome) is nondet.
%
%   Action is a ground instance of an abstract action of Domain applicable in
%   State; Outcome is its success state (sorted fluents), which differs from
%   State and satisfies the integrity constraints.

applicable(Domain, World, State, Action, Outcome) :-
    compile_model(Domain, World, Model),
    model_applicable(Model, World, State, Action, _P, Outcome).

%   No copy of the compiled action is taken: callers collect solutions with
%   findall/3, whose backtracking undoes the bindings.
model_applicable(model(Acts, _, _, Cons, Override), World, State, Action, P, Outcome) :-
    member(act(Action, P0, CQ, BF, HF), Acts),
    cq_holds(CQ, World, State),
    ground(Action),
    subtract_all(State, BF, Rest),
    append(Rest, HF, Out0),
    sort(Out0, Outcome),
    Outcome \== State,
    \+ ( member(C, Cons), cq_matches(C, World, Outcome) ),
    (   Override = just(P) -> true ; P = P0 ).

subtract_all(State, Remove, Rest) :-
    exclude(member_of_chk(Remove), State, Rest).

member_of_chk(List, X) :- memberchk(X, List).

%!  state_value(+Domain, +World, +State, -Value) is det.
%
%   Value is the maximal value of the value rules of Domain matching State
%   (0 when none matches).

state_value(Domain, World, State, Value) :-
    compile_model(Domain, World, Model),
    model_value(Model, World, State, Value).

model_value(model(_, Values, _, _, _), World, State, Value) :-
    aggregate_all(max(C), ( member(C-CQ, Values), cq_matches(CQ, World, State) ), Max),
    (   number(Max) -> Value = Max ; Value = 0 ).

%!  absorbing_state(+Domain, +World, +State) is semidet.
absorbing_state(Domain, World, State) :-
    compile_model(Domain, World, Model),
    model_absorbing(Model, World, State).

model_absorbing(model(_, _, Abs, _, _), World, State) :-
    member(CQ, Abs), cq_matches(CQ, World, State), !.

%!  consistent_state(+Domain, +World, +State) is semidet.
%
%   No integrity constraint of Domain subsumes State.
consistent_state(Domain, World, State) :-
    compile_model(Domain, World, model(_, _, _, Cons, _)),
    \+ ( member(C, Cons), cq_matches(C, World, State) ).

%!  ground_mdp(+Domain, +World, +Initial:list, +File, -Counts) is det.
%
%   Apply the abstract actions of Domain from the ground states Initial
%   until no new state appears, and write the ground MDP to File:
%
%     s <Id> <Absorbing 0/1> <Value> <State as Prolog text>
%     a <Id> <Action as Prolog text>
%     t <StateId> <ActionId> <NextStateId> <Probability> <Reward>
%
%   Ids count from 0 in order of discovery.  A `t` line is the success
%   outcome of a ground action; its failure outcome (stay in StateId with
%   probability 1 - Probability, reward 0) is implied and not written.  The
%   reward of a success is the value of its successor state.  Counts is
%   counts(States, Actions, Transitions), failures included.

ground_mdp(Domain, World, Initial, File, counts(NS, NA, NT)) :-
    must_be(list, Initial),
    setup_call_cleanup(
        open(File, write, Out, [encoding(utf8)]),
        ground_to_stream(Domain, World, Initial, Out, NS, NA, NT),
        close(Out)).

ground_to_stream(Domain, World, Initial, Out, NS, NA, NT) :-
    compile_model(Domain, World, Model),
    State = g(0, 0, 0),                 % next state id, next action id, transitions
    retractall(seen_state(_, _, _, _, _)),
    retractall(seen_action(_, _, _)),
    maplist(sort, Initial, Init),
    foldl(enqueue(Model, World, Out, State), Init, [], Q0),
    reverse(Q0, Q),
    expand(Q, Model, World, Out, State),
    arg(1, State, NS), arg(2, State, NA), arg(3, State, NT),
    retractall(seen_state(_, _, _, _, _)),
    retractall(seen_action(_, _, _)).

% seen_state(Hash, State, Id, Absorbing, Value), seen_action(Hash, Action, Id):
% keyed by term_hash/2 for first-argument indexing.
:- dynamic seen_state/5, seen_action/3.

%   enqueue(+D, +W, +Out, +G, +S, +Q0, -Q): number S if new (pushing it on Q).
enqueue(Model, World, Out, G, S, Q0, Q) :-
    state_id(Model, World, Out, G, S, _, _, New),
    (   New == true -> Q = [S|Q0] ; Q = Q0 ).

state_id(Model, World, Out, G, S, Id, V, New) :-
    term_hash(S, H),
    (   seen_state(H, S, Id, _, V)
    ->  New = false
    ;   arg(1, G, Id), Id1 is Id + 1, nb_setarg(1, G, Id1),
        ( model_absorbing(Model, World, S) -> Abs = 1 ; Abs = 0 ),
        model_value(Model, World, S, V),
        assertz(seen_state(H, S, Id, Abs, V)),
        New = true,
        format(Out, 's ~d ~d ~w ~W~n', [Id, Abs, V, S, [quoted(true), spacing(next_argument)]])
    ).

action_id(Out, G, A, Id) :-
    term_hash(A, H),
    (   seen_action(H, A, Id)
    ->  true
    ;   arg(2, G, Id), Id1 is Id + 1, nb_setarg(2, G, Id1),
        assertz(seen_action(H, A, Id)),
        format(Out, 'a ~d ~W~n', [Id, A, [quoted(true), spacing(next_argument)]])
    ).

expand([], _, _, _, _) :- !.
expand(Queue, Model, World, Out, G) :-
    foldl(expand_state(Model, World, Out, G), Queue, [], Next0),
    reverse(Next0, Next),
    expand(Next, Model, World, Out, G).

expand_state(Model, World, Out, G, S, Q0, Q) :-
    term_hash(S, H), seen_state(H, S, Sid, Abs, _), !,
    (   Abs =:= 1
    ->  Q = Q0
    ;   findall(A-(P-O), model_applicable(Model, World, S, A, P, O), AOs0),
        sort(AOs0, AOs),
        foldl(emit(Model, World, Out, G, Sid), AOs, Q0, Q)
    ).

emit(Model, World, Out, G, Sid, A-(P-O), Q0, Q) :-
    action_id(Out, G, A, Aid),
    state_id(Model, World, Out, G, O, Oid, R, New),
    F is 1 - P,
    format(Out, 't ~d ~d ~d ~w ~w~n', [Sid, Aid, Oid, P, R]),
    (   F > 0 -> T = 2 ; T = 1 ),
    arg(3, G, NT0), NT is NT0 + T, nb_setarg(3, G, NT),
    (   New == true -> Q = [O|Q0] ; Q = Q0 ).
