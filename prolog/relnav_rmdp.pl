:- module(relnav_rmdp,
          [ oi_subsumes/3,              % +General, :Holds, -Subst
            oi_subsumes_state/2,        % +General, +Specific
            applicable/5,               % +Domain, +World, +State, -Action, -Outcome
            state_value/4,              % +Domain, +World, +State, -Value
            absorbing_state/3,          % +Domain, +World, +State
            consistent_state/3,         % +Domain, +World, +State
            ground_mdp/5,               % +Domain, +World, +Initial, +File, -Counts
            token_begin/5,              % +Domain, +World, +Initial, +File, -Spec
            token_call/6,               % +Domain, +World, +Where, +Bound, +In, +Out
            token_info/3,               % +Fluent, +In, +Out
            token_texts/2,              % +In, +Out
            token_end/0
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
:- use_module(library(readutil)).
:- use_module(library(aggregate)).
:- use_module(relnav_world, [field_escape/2, field_unescape/2]).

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
call_all([A|As], World) :-
    catch(World:A, E, relnav_bridge:user_exception(E, World:A)),
    call_all(As, World).

%   A static atom is a fact of the world or a call of the domain's background
%   rules (user code, installed in the world module): the calls of rules are
%   contained (relnav_bridge:user_exception/2), so whatever they raise is
%   reported as the code of the domain file, never as relnav's own error.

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
%   until no new state appears, and write the ground MDP to File.
%
%   States and ground actions get ids from 0 in order of discovery: the
%   initial states in order, then breadth first, round by round, each
%   state's applicable (Action, P, Outcome) triples in standard order.  The
%   successor of a ground action is its success outcome, taken with
%   probability P and rewarded with the successor's value; its failure
%   outcome (stay, probability 1 - P, reward 0) is implied and not written.
%   Absorbing states are not expanded.  Counts is counts(States, Actions,
%   Transitions), failures included.
%
%   File is UTF-8 text in blocks, each a header line and its rows:
%
%     S <K>   K lines, the new states as Prolog text; one line with their K
%             absorbing flags (0/1); one line with their K values
%     A <K>   K lines, the new ground actions as Prolog text
%     T <K>   four lines of K numbers: state ids, action ids, successor
%             ids, probabilities (the reward of each is the successor's
%             value, written with that state)
%
%   Numbers in a line are separated by single spaces; the blocks come in
%   discovery order.  The abstract actions, value rules, absorbing
%   conditions and integrity constraints are compiled once into clauses
%   (the same matching as applicable/5, without interpreting the model for
%   every state), and the frontier is matched a chunk of states at a time.

ground_mdp(Domain, World, Initial, File, counts(NS, NA, NT)) :-
    must_be(list, Initial),
    compile_model(Domain, World, Model),
    setup_call_cleanup(
        install_matchers(Model, World),
        setup_call_cleanup(
            open(File, write, Out, [encoding(utf8)]),
            ground_to_stream(Initial, Out, NS, NA, NT),
            close(Out)),
        remove_matchers).

% The compiled model of the grounding in progress (see install_matchers/2).
:- dynamic g_applicable/4, g_value/2, g_absorbing/1, g_violates/1.

remove_matchers :-
    retractall(g_applicable(_, _, _, _)),
    retractall(g_value(_, _)),
    retractall(g_absorbing(_)),
    retractall(g_violates(_)).

%   install_matchers(+Model, +World): one clause per abstract action, value
%   rule, absorbing condition and integrity constraint, whose body is the
%   compiled conjunction (as cq_holds/3: fluents, then static atoms called in
%   World, then object identity, then the \= constraints).
install_matchers(model(Acts, Values, Abs, Cons, Override), World) :-
    remove_matchers,
    forall(member(CQ, Cons),
           ( cq_body(CQ, World, S, B), assertz((g_violates(S) :- B)) )),
    copy_term(Acts, Acts1),             % the model itself stays unbound
    maplist(action_goals(World, Override, S, A, P, O), Acts1, Seqs),
    foldl(pack_insert([S, A, P, O]), Seqs, [], Pack),
    pack_body(Pack, Body),
    assertz((g_applicable(S, A, P, O) :- Body)),
    forall(member(C-CQ, Values),
           ( cq_body(CQ, World, S, B), assertz((g_value(S, C) :- \+ \+ B)) )),
    forall(member(CQ, Abs),
           ( cq_body(CQ, World, S, B), assertz((g_absorbing(S) :- B)) )).

%   action_goals(+World, +Override, ?S, ?A, ?P, ?O, +Act, -Goals): the goals
%   that make A-(P-O) an applicable action of State S by the abstract action
%   Act, as a list: the compiled conjunction, then the outcome.
action_goals(World, Override, S, A, P, O, act(A0, P0, CQ, BF, HF), Goals) :-
    ( Override = just(P1) -> true ; P1 = P0 ),
    cq_goals(CQ, World, S, Gs),
    append(Gs, [relnav_rmdp:g_outcome(S, A0, BF, HF, O), A = A0, P = P1], Goals).

%   g_outcome(+S, +A, +BF, +HF, -O): the success outcome O of the ground
%   action A (body fluents BF replaced by head fluents HF), a state that
%   differs from S and violates no integrity constraint.
g_outcome(S, A, BF, HF, O) :-
    ground(A),
    subtract_all(S, BF, Rest),
    append(Rest, HF, O0),
    sort(O0, O),
    O \== S,
    \+ g_violates(O).

%   A *pack* (Blockeel et al.'s query packs) shares the common prefixes of
%   the actions' goal lists: a list of node(Goal, Pack) alternatives.  A goal
%   is shared when it is identical up to the variables first bound by it.
%   The solutions are those of the actions one by one (the goals are pure),
%   found with each shared goal proved once.
pack_insert(Seen, [G|Gs], Pack0, Pack) :-
    pack_insert_(Pack0, G, Gs, Seen, Pack).

pack_insert_([], G, Gs, _, [node(G, Sub)]) :-
    chain(Gs, Sub).
pack_insert_([node(G0, Sub0)|Ns], G, Gs, Seen, [node(G0, Sub)|Ns]) :-
    same_goal(G, G0, Seen), !,
    term_variables(Seen-G0, Seen1),
    (   Gs == []
    ->  Sub = Sub0
    ;   Gs = [G1|Gs1], pack_insert_(Sub0, G1, Gs1, Seen1, Sub)
    ).
pack_insert_([N|Ns], G, Gs, Seen, [N|Ns1]) :-
    pack_insert_(Ns, G, Gs, Seen, Ns1).

chain([], []).
chain([G|Gs], [node(G, Sub)]) :- chain(Gs, Sub).

%   same_goal(?G, +G0, +Seen): G is G0 once the variables of G not in Seen
%   are bound (in order) to those of G0 not in Seen; if so, they are.
same_goal(G, G0, Seen) :-
    fresh_variables(G, Seen, F),
    fresh_variables(G0, Seen, F0),
    \+ \+ ( F = F0, G == G0 ),
    F = F0.

fresh_variables(T, Seen, Fresh) :-
    term_variables(T, Vs),
    exclude(var_memberchk(Seen), Vs, Fresh).

var_memberchk(Seen, V) :-
    member(X, Seen), X == V, !.

pack_body([], true).
pack_body([N], B) :- !,
    node_body(N, B).
pack_body([N|Ns], (B ; Bs)) :-
    node_body(N, B),
    pack_body(Ns, Bs).

node_body(node(G, []), G) :- !.
node_body(node(G, Sub), (G, B)) :-
    pack_body(Sub, B).

cq_goals(cq(Vs, Cs, Fluents, Statics, Constraints), World, S, Goals) :-
    member_goals(Fluents, S, Gf),
    qualified_goals(Statics, World, Gs),
    oi_goals(Vs, Cs, Go),
    constraint_goals(Constraints, Gc),
    append([Gf, Gs, Go, Gc], Goals).

cq_body(CQ, World, S, Body) :-
    cq_goals(CQ, World, S, Goals),
    list_conj(Goals, Body).

member_goals([], _, []).
member_goals([F|Fs], S, [lists:member(F, S)|Gs]) :- member_goals(Fs, S, Gs).

qualified_goals([], _, []).
qualified_goals([A|As], W, [G|Gs]) :-
    (   callable(A), predicate_property(W:A, number_of_rules(R)), R > 0
    ->  G = catch(W:A, E, relnav_bridge:user_exception(E, W:A))
    ;   G = W:A
    ),
    qualified_goals(As, W, Gs).

constraint_goals([], []).
constraint_goals([C|Cs], [relnav_rmdp:constraint_holds(C)|Gs]) :- constraint_goals(Cs, Gs).

%   The object-identity test of oi_ok/2, unfolded: bound variables pairwise
%   \==, and none of them a constant of the conjunction.
oi_goals(Vs, Cs, Goals) :-
    pair_goals(Vs, Gp),
    (   Cs == []
    ->  Gc = []
    ;   constant_goals(Vs, Cs, Gc)
    ),
    append(Gp, Gc, Goals).

pair_goals([], []).
pair_goals([V|Vs], Goals) :-
    distinct_goals(Vs, V, Goals, Tail),
    pair_goals(Vs, Tail).

distinct_goals([], _, Tail, Tail).
distinct_goals([W|Ws], V, [relnav_rmdp:oi_distinct(V, W)|Gs], Tail) :-
    distinct_goals(Ws, V, Gs, Tail).

constant_goals([], _, []).
constant_goals([V|Vs], Cs, [relnav_rmdp:oi_not_constant(V, Cs)|Gs]) :-
    constant_goals(Vs, Cs, Gs).

oi_distinct(X, Y) :-
    (   nonvar(X), nonvar(Y) -> X \== Y ; true ).

oi_not_constant(X, Cs) :-
    (   nonvar(X) -> \+ memberchk(X, Cs) ; true ).

list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :- list_conj(Gs, C).

ground_to_stream(Initial, Out, NS, NA, NT) :-
    G = g(0, 0, 0, 128_000_000),        % next state id, action id, transitions; GC bound
    trie_new(States),
    trie_new(Actions),
    initial_queue(Initial, States, G, Out, Queue),
    expand(Queue, States, Actions, G, Out),
    trie_destroy(States),               % free their memory now, not at the next atom GC
    trie_destroy(Actions),
    arg(1, G, NS), arg(2, G, NA), arg(3, G, NT).

%   (A predicate of its own, so that its lists are garbage once it returns.)
initial_queue(Initial, States, G, Out, Queue) :-
    maplist(sort, Initial, Init),
    foldl(initial_state(States, G), Init, [], New0),
    reverse(New0, New),
    write_states(Out, New),
    maplist([st(I, S, Ab, _), q(I, S, Ab)]>>true, New, Queue).

initial_state(States, G, S, New0, New) :-
    state_id(States, G, S, _, New0, New).

%   state_id(+Trie, +G, +S, -Id, +New0, -New): the id of S, numbering it
%   (and pushing st(Id, S, Absorbing, Value) on New) if new.
state_id(States, G, S, Id, New0, New) :-
    (   trie_lookup(States, S, Id)
    ->  New = New0
    ;   arg(1, G, Id), Id1 is Id + 1, nb_setarg(1, G, Id1),
        ( \+ \+ g_absorbing(S) -> Abs = 1 ; Abs = 0 ),
        aggregate_all(max(C), g_value(S, C), Max),
        ( number(Max) -> V = Max ; V = 0 ),
        trie_insert(States, S, Id),
        New = [st(Id, S, Abs, V)|New0]
    ).

action_id(Actions, G, A, Id, New0, New) :-
    (   trie_lookup(Actions, A, Id)
    ->  New = New0
    ;   arg(2, G, Id), Id1 is Id + 1, nb_setarg(2, G, Id1),
        trie_insert(Actions, A, Id),
        New = [A|New0]
    ).

expand([], _, _, _, _) :- !.
expand(Queue, States, Actions, G, Out) :-
    expand_chunks(Queue, States, Actions, G, Out, Next0, []),
    expand(Next0, States, Actions, G, Out).

%   The frontier is matched in chunks, to bound the memory of one findall/3.
expand_chunks([], _, _, _, _, Next, Next) :- !.
expand_chunks(Queue, States, Actions, G, Out, Next, Tail) :-
    take_chunk(4096, Queue, Chunk, Rest),
    findall(Sid-(A-(P-O)),
            ( member(q(Sid, S, 0), Chunk), g_applicable(S, A, P, O) ),
            Found),
    group_pairs_by_key(Found, Groups),
    foldl(emit_state(States, Actions, G), Groups, e([], [], []), e(NS0, NA0, NT0)),
    reverse(NS0, NewStates), reverse(NA0, NewActions), reverse(NT0, Trans),
    write_states(Out, NewStates),
    write_actions(Out, NewActions),
    write_transitions(Out, Trans, G),
    bound_garbage(G),
    maplist([st(I, S, Ab, _), q(I, S, Ab)]>>true, NewStates, Qs),
    append(Qs, Next1, Next),
    expand_chunks(Rest, States, Actions, G, Out, Next1, Tail).

%   What a chunk leaves on the global stack is garbage once it is written;
%   collect it before it makes the stacks grow (SWI-Prolog would rather
%   enlarge them than collect often): when the stack holds 128 MB more than
%   was live after the last collection.
bound_garbage(G) :-
    statistics(globalused, Used),
    arg(4, G, Limit),
    (   Used > Limit
    ->  garbage_collect,
        statistics(globalused, Live),
        Limit1 is Live + 128_000_000,
        nb_setarg(4, G, Limit1)
    ;   true
    ).

take_chunk(0, Rest, [], Rest) :- !.
take_chunk(_, [], [], []) :- !.
take_chunk(N, [X|Xs], [X|Ys], Rest) :-
    N1 is N - 1,
    take_chunk(N1, Xs, Ys, Rest).

emit_state(States, Actions, G, Sid-AOs0, E0, E) :-
    sort(AOs0, AOs),
    foldl(emit(States, Actions, G, Sid), AOs, E0, E).

emit(States, Actions, G, Sid, A-(P-O), e(S0, A0, T0), e(S, A1, [t(Sid, Aid, Oid, P)|T0])) :-
    action_id(Actions, G, A, Aid, A0, A1),
    state_id(States, G, O, Oid, S0, S).

write_states(_, []) :- !.
write_states(Out, New) :-
    length(New, K),
    format(Out, 'S ~d~n', [K]),
    forall(member(st(_, S, _, _), New), write_text_line(Out, S)),
    maplist([st(_, _, Ab, _), Ab]>>true, New, Abs),
    maplist([st(_, _, _, V), V]>>true, New, Vs),
    write_numbers(Out, Abs),
    write_numbers(Out, Vs).

write_actions(_, []) :- !.
write_actions(Out, New) :-
    length(New, K),
    format(Out, 'A ~d~n', [K]),
    forall(member(A, New), write_text_line(Out, A)).

write_transitions(_, [], _) :- !.
write_transitions(Out, Ts, G) :-
    length(Ts, K),
    format(Out, 'T ~d~n', [K]),
    maplist([t(X, _, _, _), X]>>true, Ts, Ss), write_numbers(Out, Ss),
    maplist([t(_, X, _, _), X]>>true, Ts, As), write_numbers(Out, As),
    maplist([t(_, _, X, _), X]>>true, Ts, Os), write_numbers(Out, Os),
    maplist([t(_, _, _, X), X]>>true, Ts, Ps), write_numbers_memo(Out, Ps),
    aggregate_all(count, ( member(P, Ps), 1 - P > 0 ), Fails),
    arg(3, G, NT0), NT is NT0 + K + Fails, nb_setarg(3, G, NT).

write_text_line(Out, T) :-
    write_term(Out, T, [quoted(true), spacing(next_argument)]),
    nl(Out).

write_numbers(Out, Ns) :-
    atomic_list_concat(Ns, ' ', Line),
    write(Out, Line),
    nl(Out).

%   As write_numbers/2 for a column of few distinct numbers (probabilities): each distinct one among the first 16 is written to text once
%   (writing a float costs ten times writing an atom).
write_numbers_memo(Out, Ns) :-
    number_texts(Ns, [], 0, Ts),
    write_numbers(Out, Ts).

number_texts([], _, _, []).
number_texts([N|Ns], Memo, K, [T|Ts]) :-
    (   integer(N)
    ->  T = N, Memo1 = Memo, K1 = K
    ;   memberchk(N-T0, Memo)
    ->  T = T0, Memo1 = Memo, K1 = K
    ;   format(atom(T), '~w', [N]),
        (   K < 16 -> Memo1 = [N-T|Memo], K1 is K + 1 ; Memo1 = Memo, K1 = K )
    ),
    number_texts(Ns, Memo1, K1, Ts).


                 /*******************************
                 *   TOKEN MODELS, IN BULK      *
                 *******************************/

%   A *token model* is an RMDP whose states are single fluents F(X) over one
%   fluent predicate F/1: every initial state is [F(X)], every abstract action
%   has exactly one body fluent F(V) and one head fluent F(U), and every
%   argument in the model is a variable, an atom or an integer.  Its ground
%   actions are the solutions of a join of the world's facts, which
%   relnav.mdp.tokens computes on integer-coded columns; the predicates below
%   hand it the model as data, the facts as columns, and evaluate in Prolog,
%   in bulk, everything that is not a plain fact: background rules and other
%   calls (on the tuples the join reaches, bound as ground_mdp/5 binds them),
%   value rules, absorbing conditions and integrity constraints (through the
%   same compiled clauses as ground_mdp/5).  Values cross in files of
%   columns:
%
%     a K N   then N characters: K atoms joined by tabs
%     i K N   then N characters: K integers joined by spaces
%     m K N   a line of K type flags (0 atom, 1 integer), then N
%             characters: the K values joined by tabs
%     n K N   then N characters: K numbers as write/1 writes them
%
%   each block followed by a newline.

%!  token_begin(+Domain, +World, +Initial:list, +File, -Spec) is det.
%
%   If Domain on World with the initial states Initial is a token model,
%   install the compiled model (as ground_mdp/5 does; token_end/0 removes
%   it), write to File the columns of the initial states (their fluent
%   arguments, then those of their absorbing flags, values and violation
%   flags that Python does not compute itself, see below) and of every fact
%   predicate the model's conjunctions match, and unify Spec with
%   `spec(F, Acts, Preds, States, Ops)`: the fluent name; one
%   `act(Name, Arity, PText, Fluent, Statics, Head, U, NVars, Consts, Cons)`
%   per abstract action (variables as v(I), constants as a(Atom) or
%   i(Integer); Statics a list of fact(PredIndex, Args) or call(Name/Arity,
%   Args)); the
%   fact predicates Name/Arity in the order of their columns;
%   `states(Values, Absorbing, Violations)`, each `py(Conds)` when every
%   conjunction of its kind matches fluents and facts only, so that Python
%   evaluates it (Conds a list of `cond(Fluents, Statics, NVars, Consts,
%   Cons)`, for values `C-cond(...)` with C's text), else `pl` (written
%   here; for violations, `pl` when the constraints call no user code and
%   `lazy` when they do: then only the outcomes met are checked, by
%   token_info/3); and the operator names (whose atoms write_term/3 may not
%   write plainly).  Otherwise Spec is `none` and nothing stays installed.

token_begin(Domain, World, Initial, File, Spec) :-
    must_be(list, Initial),
    compile_model(Domain, World, Model),
    (   token_spec(Domain, World, Model, F, Acts, Preds, States),
        maplist(sort, Initial, Init),
        maplist(initial_token(F), Init, Tokens)
    ->  install_matchers(Model, World),
        (   catch(setup_call_cleanup(
                      open(File, write, Out, [encoding(utf8)]),
                      token_write_begin(Out, World, F, Tokens, Preds, States),
                      close(Out)),
                  E, (remove_matchers, throw(E)))
        ->  findall(N, current_op(_, _, N), Ops0),
            sort(Ops0, Ops),
            Spec = spec(F, Acts, Preds, States, Ops)
        ;   remove_matchers,
            Spec = none
        )
    ;   Spec = none
    ).

%!  token_end is det.
%
%   Remove the compiled model token_begin/5 installed.
token_end :-
    remove_matchers.

token_spec(Domain, World, model(Acts0, Values0, Abs0, Cons0, Override), F, Acts, Preds,
           states(Values, Abs, Viol)) :-
    findall(N/A, Domain:fluent(N/A), [F/1]),
    maplist(token_act(World, F, Override), Acts0, Acts1),
    (   maplist(value_cond(World, F), Values0, Vs) -> Values1 = py(Vs) ; Values1 = pl ),
    (   maplist(token_cond(World, F), Abs0, As) -> Abs1 = py(As) ; Abs1 = pl ),
    (   maplist(token_cond(World, F), Cons0, Cs)
    ->  Viol1 = py(Cs)
    ;   forall(member(cq(_, _, _, Statics, _), Cons0),
               forall(member(S, Statics), fact_predicate(World, S)))
    ->  Viol1 = pl
    ;   Viol1 = lazy
    ),
    findall(P, ( ( member(act(_, _, _, _, Ss, _, _, _, _, _), Acts1)
                 ; member(py(Conds), [Values1, Abs1, Viol1]), member(Cond, Conds),
                   ( Cond = _-cond(_, Ss, _, _, _) ; Cond = cond(_, Ss, _, _, _) ) ),
                 member(fact(P, _), Ss) ),
            Ps0),
    sort(Ps0, Preds),
    maplist(index_facts(Preds), Acts1, Acts),
    maplist(index_cond_kind(Preds), [Values1, Abs1, Viol1], [Values, Abs, Viol]).

%   A conjunction of the fluent F/1 and fact predicates only, as data.
token_cond(World, F, cq(Vs, Cs, Fluents, Statics0, Cons), cond(FTs, Statics, NVars, CsT, ConsT)) :-
    copy_term(cq(Vs, Cs, Fluents, Statics0, Cons), cq(Vs1, Cs1, Fl1, St1, Co1)),
    length(Vs1, NVars),
    maplist(fluent_arg(Vs1, F), Fl1, FTs),
    maplist(fact_predicate(World), St1),
    maplist(token_static(World, Vs1), St1, Statics),
    forall(member(S, Statics), S = fact(_, _)),
    maplist(tok_arg(Vs1), Cs1, CsT),
    maplist(token_ne(Vs1), Co1, ConsT).

value_cond(World, F, C-CQ, CT-Cond) :-
    number(C),
    number_text(C, CT),
    token_cond(World, F, CQ, Cond).

fluent_arg(Vs, F, Atom, T) :-
    Atom =.. [F, X],
    tok_arg(Vs, X, T).

index_cond_kind(Preds, py(Conds0), py(Conds)) :- !,
    maplist(index_cond(Preds), Conds0, Conds).
index_cond_kind(_, K, K).

index_cond(Preds, C-cond(Fl, Ss0, N, Cs, Co), C-cond(Fl, Ss, N, Cs, Co)) :- !,
    maplist(index_fact(Preds), Ss0, Ss).
index_cond(Preds, cond(Fl, Ss0, N, Cs, Co), cond(Fl, Ss, N, Cs, Co)) :-
    maplist(index_fact(Preds), Ss0, Ss).

token_act(World, F, Override, act(A0, P0, CQ, BF, HF),
          act(Name, Arity, PText, FT, Statics, HeadT, UT, NVars, CsT, ConsT)) :-
    copy_term(A0-CQ-BF-HF, A-cq(Vs0, Cs, [FA], Statics0, Cons)-BF1-[FH]),
    BF1 = [FA],
    FA =.. [F, X], FH =.. [F, U],
    term_variables(Vs0-A-U, Vs),
    length(Vs0, NVars),
    callable(A),
    A =.. [Name|Args],
    length(Args, Arity),
    ( Override = just(P) -> true ; P = P0 ),
    number_text(P, PText),
    tok_arg(Vs, X, FT),
    maplist(tok_arg(Vs), Args, HeadT),
    tok_arg(Vs, U, UT),
    maplist(tok_arg(Vs), Cs, CsT),
    maplist(token_static(World, Vs), Statics0, Statics),
    maplist(token_ne(Vs), Cons, ConsT).

number_text(N, T) :-
    (   integer(N) -> T = N ; format(atom(T), '~w', [N]) ).

%   token_static(+World, +Vs, +Atom, -S): Atom as fact(N/A, Args) (a fact
%   predicate of positive arity: joined on its columns) or call(N/A, Args)
%   (called in Prolog per tuple, see token_call/6).  Fails on a control
%   construct (see control_construct/1): called on its own it would not do
%   what it does in the body of a clause.
token_static(World, Vs, Atom, S) :-
    callable(Atom),
    \+ control_construct(Atom),
    Atom =.. [N|Args],
    maplist(tok_arg(Vs), Args, ArgsT),
    length(Args, A),
    (   A > 0, fact_predicate(World, Atom) -> S = fact(N/A, ArgsT) ; S = call(N/A, ArgsT) ).

%   control_construct(+Goal): a goal whose meaning in a clause body is not
%   that of calling it on its own: the cut (and the cut inside the
%   transparent control constructs).
control_construct(G) :-
    functor(G, N, A),
    memberchk(N/A, [!/0, (',')/2, (;)/2, (->)/2, (*->)/2, ('|')/2, (\+)/1, not/1, call/1]).

token_ne(Vs, X \= Y, ne(XT, YT)) :-
    tok_arg(Vs, X, XT),
    tok_arg(Vs, Y, YT).

index_facts(Preds, act(N, Ar, P, FT, Ss0, H, U, NV, Cs, Co), act(N, Ar, P, FT, Ss, H, U, NV, Cs, Co)) :-
    maplist(index_fact(Preds), Ss0, Ss).

index_fact(Preds, fact(P, Args), fact(I, Args)) :- !,
    nth0(I, Preds, P), !.
index_fact(_, S, S).

tok_arg(Vs, X, v(I)) :- var(X), !,
    nth0(I, Vs, V), V == X, !.
tok_arg(_, X, a(X)) :- token_atom(X), !.
tok_arg(_, X, i(X)) :- integer(X).

token_atom(X) :- atom(X), X \== [], X \== '[]'.
token_value(X) :- ( token_atom(X) -> true ; integer(X) ).

%   fact_predicate(+World, +Atom): Atom's predicate is defined in World by
%   facts only (no rules): calling it runs no user code.
fact_predicate(World, Atom) :-
    callable(Atom),
    functor(Atom, N, A), functor(H, N, A),
    predicate_property(World:H, defined),
    \+ predicate_property(World:H, imported_from(_)),
    predicate_property(World:H, number_of_rules(0)).

initial_token(F, [S], X) :-
    compound(S), S =.. [F, X],
    token_value(X).

token_write_begin(Out, World, F, Tokens, Preds, states(Values, Absorbing, Violations)) :-
    write_column(Out, Tokens),
    maplist(token_state(F), Tokens, States),
    (   Absorbing == pl
    ->  maplist([S, Ab]>>( \+ \+ g_absorbing(S) -> Ab = 1 ; Ab = 0 ), States, Abs),
        write_column(Out, Abs)
    ;   true
    ),
    (   Values == pl
    ->  maplist(state_value_, States, Vs),
        write_number_column(Out, Vs)
    ;   true
    ),
    (   Violations == pl
    ->  maplist([S, V]>>( \+ \+ g_violates(S) -> V = 1 ; V = 0 ), States, Viol),
        write_column(Out, Viol)
    ;   true
    ),
    forall(member(N/A, Preds), write_fact_columns(Out, World, N, A)).

token_state(F, X, [S]) :- S =.. [F, X].

state_value_(S, V) :-
    aggregate_all(max(C), g_value(S, C), Max),
    ( number(Max) -> V = Max ; V = 0 ).

write_fact_columns(Out, World, N, A) :-
    functor(H, N, A),
    findall(H, catch(World:H, E, relnav_bridge:user_exception(E, World:H)), Hs),
    forall(between(1, A, I),
           ( maplist(arg(I), Hs, Col), write_column(Out, Col) )),
    first_argument_lookup(World, Hs).

%   first_argument_lookup(+World, +Facts): look a fact predicate up once
%   with its first argument bound, as ground_mdp/5 first looks up the facts
%   an action body matches, so that SWI-Prolog's just-in-time indexing builds
%   the index it builds there.  (Left to a background rule calling con(R, R1)
%   with both bound, it would build a two-argument index instead: over the
%   2x10^5 doors of a 10^5-place building 0.1 s to build and as much again to
%   free with the world.)
first_argument_lookup(World, [H|_]) :-
    compound(H), functor(H, N, A), A >= 2, !,
    arg(1, H, X),
    functor(G, N, A),
    arg(1, G, X),
    \+ \+ catch(World:G, E, relnav_bridge:user_exception(E, World:G)).
first_argument_lookup(_, _).

%   write_column(+Out, +Values): fails unless every value is an atom or an
%   integer.
write_column(Out, Vals) :-
    length(Vals, K),
    (   maplist(token_atom, Vals)
    ->  atomic_list_concat(Vals, '\t', Text), Kind = a
    ;   maplist(integer, Vals)
    ->  atomic_list_concat(Vals, ' ', Text), Kind = i
    ;   maplist(type_flag, Vals, Flags)
    ->  atomic_list_concat(Vals, '\t', Text), Kind = m
    ),
    atom_length(Text, Len),
    format(Out, '~w ~d ~d~n', [Kind, K, Len]),
    (   Kind == m -> write_numbers(Out, Flags) ; true ),
    write(Out, Text),
    nl(Out).

type_flag(X, 0) :- token_atom(X), !.
type_flag(X, 1) :- integer(X).

write_number_column(Out, Ns) :-
    length(Ns, K),
    atomic_list_concat(Ns, ' ', Text),
    atom_length(Text, Len),
    format(Out, 'n ~d ~d~n', [K, Len]),
    write(Out, Text),
    nl(Out).

%!  token_call(+Domain, +World, +Where, +Bound:list, +In, +Out) is det.
%
%   Where is `at(ActionIndex, StaticIndex)`, a static atom of the token
%   model that is not a plain fact (a background rule, a built-in).  In is
%   a file of tuples, one a line: the values (typed fields, see
%   read_token_fields/2) of the variables numbered Bound, in that order.
%   Call the atom, as ground_mdp/5 calls it, once per tuple with those
%   variables bound, and write to Out a line per solution: the tuple's index
%   and the values of the atom's other variables (in the order they first
%   occur in the atom).  Fails if a solution leaves one of them unbound or bound to
%   anything but an atom or an integer.

token_call(Domain, World, at(AI, SI), Bound, In, Out) :-
    compile_model(Domain, World, model(Acts, _, _, _, _)),
    nth0(AI, Acts, act(A0, _, CQ, _, HF)),
    copy_term(A0-CQ-HF, A-cq(Vs0, _, _, Statics, _)-[FH]),
    FH =.. [_, U],
    term_variables(Vs0-A-U, Vs),
    nth0(SI, Statics, Atom),
    qualified_goals([Atom], World, [Goal]),
    term_variables(Atom, AVs),
    exclude(bound_var(Vs, Bound), AVs, Free),
    setup_call_cleanup(open(In, read, IS, [encoding(utf8)]),
        setup_call_cleanup(open(Out, write, OS, [encoding(utf8)]),
                           call_tuples(IS, OS, 0, Vs, Bound, Free, Goal),
                           close(OS)),
        close(IS)).

bound_var(Vs, Bound, V) :-
    member(I, Bound), nth0(I, Vs, W), W == V, !.

call_tuples(IS, OS, K, Vs, Bound, Free, Goal) :-
    read_line_to_string(IS, Line),
    (   Line == end_of_file
    ->  true
    ;   read_token_fields(Line, Values),
        \+ \+ ( bind_numbered(Bound, Values, Vs),
                forall(call(Goal),
                       ( maplist(token_value, Free),
                         write_token_fields(OS, [K|Free]) )) ),
        K1 is K + 1,
        call_tuples(IS, OS, K1, Vs, Bound, Free, Goal)
    ).

bind_numbered([], [], _).
bind_numbered([I|Is], [X|Xs], Vs) :-
    nth0(I, Vs, X),
    bind_numbered(Is, Xs, Vs).

%   A line of typed fields, joined by tabs: `a` and the atom's text, or `i`
%   and the integer; the text is escaped by relnav_world:field_escape/2.
read_token_fields("", []) :- !.
read_token_fields(Line, Values) :-
    split_string(Line, "\t", "", Fields),
    maplist(token_field, Fields, Values).

token_field(S, X) :-
    sub_string(S, 0, 1, _, T),
    sub_string(S, 1, _, 0, R),
    (   T == "a" -> field_unescape(R, X)
    ;   T == "i" -> number_string(X, R), integer(X)
    ).

write_token_fields(OS, Values) :-
    maplist(field_text, Values, Texts),
    atomic_list_concat(Texts, '\t', Line),
    write(OS, Line),
    nl(OS).

field_text(X, T) :-
    (   integer(X)
    ->  atom_concat(i, X, T)
    ;   field_escape(X, E),
        atom_concat(a, E, T)
    ).

%!  token_info(+Fluent, +In, +Out) is det.
%
%   For each value X in In (typed fields, one a line), write a line to Out:
%   `1` if the state [Fluent(X)] violates an integrity constraint of the
%   installed model, else `0 Absorbing Value` (as ground_mdp/5 numbers a
%   new state).
token_info(F, In, Out) :-
    setup_call_cleanup(open(In, read, IS, [encoding(utf8)]),
        setup_call_cleanup(open(Out, write, OS, [encoding(utf8)]),
                           info_lines(IS, OS, F),
                           close(OS)),
        close(IS)).

info_lines(IS, OS, F) :-
    read_line_to_string(IS, Line),
    (   Line == end_of_file
    ->  true
    ;   read_token_fields(Line, [X]),
        token_state(F, X, S),
        (   \+ \+ g_violates(S)
        ->  format(OS, '1~n', [])
        ;   ( \+ \+ g_absorbing(S) -> Ab = 1 ; Ab = 0 ),
            state_value_(S, V),
            format(OS, '0 ~w ~w~n', [Ab, V])
        ),
        info_lines(IS, OS, F)
    ).

%!  token_texts(+In, +Out) is det.
%
%   For each line of In, write the text ground_mdp/5 writes for the term it
%   describes: `s` and a fluent name and value (typed fields): the state
%   [Name(Value)]; `c`, a name and values: the compound (or atom) Name(Values).
token_texts(In, Out) :-
    setup_call_cleanup(open(In, read, IS, [encoding(utf8)]),
        setup_call_cleanup(open(Out, write, OS, [encoding(utf8)]),
                           text_lines(IS, OS),
                           close(OS)),
        close(IS)).

text_lines(IS, OS) :-
    read_line_to_string(IS, Line),
    (   Line == end_of_file
    ->  true
    ;   read_token_fields(Line, [Kind, Name|Args]),
        T =.. [Name|Args],
        (   Kind == s -> write_text_line(OS, [T]) ; write_text_line(OS, T) ),
        text_lines(IS, OS)
    ).
