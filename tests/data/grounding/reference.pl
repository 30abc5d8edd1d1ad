:- module(relnav_rmdp_reference, [ground_mdp_reference/5]).
/** <module> The grounding of relnav_rmdp as it was before it was batched (test reference)

A frozen copy of the per-state, text-writing fixpoint, kept only so that the
tests can check that the faster grounding computes the identical ground MDP
(same ids, same order).  It writes the old line format:

  s <Id> <Absorbing 0/1> <Value> <State>   a <Id> <Action>   t <S> <A> <S'> <P> <R>
*/
:- use_module(library(apply)).
:- use_module(library(lists)).

ground_mdp_reference(Domain, World, Initial, File, counts(NS, NA, NT)) :-
    must_be(list, Initial),
    setup_call_cleanup(
        open(File, write, Out, [encoding(utf8)]),
        ground_to_stream(Domain, World, Initial, Out, NS, NA, NT),
        close(Out)).

ground_to_stream(Domain, World, Initial, Out, NS, NA, NT) :-
    relnav_rmdp:compile_model(Domain, World, Model),
    State = g(0, 0, 0),
    retractall(seen_state(_, _, _, _, _)),
    retractall(seen_action(_, _, _)),
    maplist(sort, Initial, Init),
    foldl(enqueue(Model, World, Out, State), Init, [], Q0),
    reverse(Q0, Q),
    expand(Q, Model, World, Out, State),
    arg(1, State, NS), arg(2, State, NA), arg(3, State, NT),
    retractall(seen_state(_, _, _, _, _)),
    retractall(seen_action(_, _, _)).

:- dynamic seen_state/5, seen_action/3.

enqueue(Model, World, Out, G, S, Q0, Q) :-
    state_id(Model, World, Out, G, S, _, _, New),
    (   New == true -> Q = [S|Q0] ; Q = Q0 ).

state_id(Model, World, Out, G, S, Id, V, New) :-
    term_hash(S, H),
    (   seen_state(H, S, Id, _, V)
    ->  New = false
    ;   arg(1, G, Id), Id1 is Id + 1, nb_setarg(1, G, Id1),
        ( relnav_rmdp:model_absorbing(Model, World, S) -> Abs = 1 ; Abs = 0 ),
        relnav_rmdp:model_value(Model, World, S, V),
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
    ;   findall(A-(P-O), relnav_rmdp:model_applicable(Model, World, S, A, P, O), AOs0),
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
