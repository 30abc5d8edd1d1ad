:- module(relnav_coverage,
          [ tilde_set_node/3,           % +Data, +Node, +Ids
            tilde_node_counts/3,        % +Data, +Node, -Counts
            tilde_score/5,              % +Data, +Node, +Path, +Candidates, -Counts
            tilde_score_pack/6,         % +Data, +Node, +Path, +Forest, +NCand, -Counts
            tilde_score_pack_timed/7,   % +Data, +Node, +Path, +Forest, +NCand, -Counts, -Seconds
            tilde_score_pack_vars_timed/8, % +Data, +Node, ?Key, +Path, +Forest, +NCand, -Counts, -Secs
            tilde_score_timed/6,        % +Data, +Node, +Path, +Candidates, -Counts, -Seconds
            tilde_score_per_candidate/5,% +Data, +Node, +Path, +Candidates, -Counts
            tilde_split/7,              % +Data, +Node, +Path, +Cand, +Yes, +No, -YesNoCounts
            tilde_free_nodes/1,         % +Data
            tilde_classify/4,           % +Data, +Rules, +Ids, -Classes
            tilde_leaf_bindings/5,      % +Data, +Node, +Path, +Options, -Scores
            tilde_native_count/4,       % +Data, +Ids, +Conj, -Count
            tilde_program_classify/4,   % +Module, +Head, +Examples, -Classes
            tilde_program_classify_keys/4 % +Module, +Target, +Examples, -Classes
          ]).
/** <module> Coverage counting for relational decision trees (TILDE)

Queries are lists of literals in *user form* (see relnav_tilde_data), with
variables numbered as '$VAR'(N) (N >= 1; '$VAR'(0) is the example number).

A *node* is a subset of the examples kept here (node_set/3, a list of
Id-ClassIndex pairs) so that Python refers to it by an integer only.  One
call of tilde_score/5 scores every candidate refinement of a node: for each
it returns the number of the node's examples per class for which
`Path, Candidate` succeeds.

Scoring uses a *query pack* (Blockeel, Dehaspe, Demoen, Janssens, Ramon and
Vandecasteele, "Improving the efficiency of inductive logic programming
through the use of query packs", JAIR 16, 2002): the candidates of a node
share the node's path, so for every example the path is proved once, and
the candidates' literals are tried below each of its solutions as a trie
(candidates with a common first literal, e.g. a literal and its lookahead
extensions, share that literal's proof).  A branch of the trie is left as
soon as every candidate below it is decided for the example, and the
example is left as soon as every candidate is.  The counts are those of
proving each candidate's query `Path, Candidate` on its own, in Prolog's
order: a candidate is covered iff a solution is found before an error
(e.g. comparing an atom with a number) is raised in its own search; an
error decides the candidates below the failing literal as not covered.
Only error(_, _) other than a resource error is caught that way: any other
exception raised by the background (a resource error, a thrown term) is
reported as the user code's (relnav_bridge:user_exception/2), and the
bridge's limit exceptions pass unchanged.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(varnumbers)).
:- use_module(relnav_tilde_data).

:- dynamic
    node_set/3.                     % node_set(Data, Node, Pairs)

%!  tilde_set_node(+Data, +Node, +Ids) is det.
%
%   Node (an integer chosen by the caller) is the set of examples Ids.

tilde_set_node(Data, Node, Ids) :-
    must_be(list(integer), Ids),
    findall(Id-C, ( member(Id, Ids), tilde_example(Data, Id, C, _) ), Pairs),
    retractall(node_set(Data, Node, _)),
    assertz(node_set(Data, Node, Pairs)).

%!  tilde_node_counts(+Data, +Node, -Counts) is det.
%
%   Counts is the number of the node's examples per class.

tilde_node_counts(Data, Node, Counts) :-
    node_set(Data, Node, Pairs),
    class_counts(Data, Pairs, Counts).

n_classes(Data, NC) :-
    tilde_classes(Data, Cs),
    length(Cs, NC).

class_counts(Data, Pairs, Counts) :-
    n_classes(Data, NC),
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(member(_-C, Pairs), inc(Acc, C)),
    Acc =.. [_|Counts].

inc(Acc, C) :- arg(C, Acc, V0), V1 is V0 + 1, nb_setarg(C, Acc, V1).

%!  tilde_score(+Data, +Node, +Path, +Candidates, -Counts) is det.
%
%   Path is the list of literals (user form, '$VAR'-numbered) of the
%   yes-path to Node; Candidates a list of literal lists.  Counts has one
%   list per candidate: the number of the node's examples per class for
%   which Path followed by the candidate succeeds.  Evaluated as one query
%   pack (see the module documentation).

tilde_score(_, _, _, [], []) :- !.
tilde_score(Data, Node, Path, Cands, Counts) :-
    length(Cands, NCand),
    numlist(1, NCand, Is),
    pairs_keys_values(Items, Is, Cands),
    build_trie(Items, [1], 2, NNodes, Kids, Anc0, []),
    score_pack(Data, Node, Path, NCand, NNodes, Kids, Anc0, Counts).

%!  tilde_score_pack(+Data, +Node, +Path, +Forest, +NCand, -Counts) is det.
%
%   As tilde_score/5, with the NCand candidates given as a forest of their
%   literals: Forest is a list of p(Lit, Ends, Kids), Ends the numbers
%   (1..NCand) of the candidates whose last literal is Lit (after the
%   literals of the ancestors), Kids a forest of the literals that follow.
%   Every candidate number ends exactly once.  Counts is in candidate
%   number order.

tilde_score_pack(_, _, _, _, 0, []) :- !.
tilde_score_pack(Data, Node, Path, Forest, NCand, Counts) :-
    must_be(list, Forest),
    number_forest(Forest, [1], 2, NNodes, Kids, Anc0, []),
    score_pack(Data, Node, Path, NCand, NNodes, Kids, Anc0, Counts).

number_forest([], _, J, J, [], A, A).
number_forest([p(L, Ends, Sub)|Ps], Ancs, J0, J, [n(J0, L, Ends, Kids, Under)|Ns], A0, A) :-
    Ancs1 = [J0|Ancs],
    (   Sub == [] -> EA = Ancs ; EA = Ancs1 ),   % a leaf keeps no count of its own
    findall(I-EA, member(I, Ends), EndAnc),
    append(EndAnc, A1, A0),
    J1 is J0 + 1,
    number_forest(Sub, Ancs1, J1, J2, Kids, A1, A2),
    foldl(node_under, Kids, Ends, Under0),
    sort(Under0, Under),
    number_forest(Ps, Ancs, J2, J, Ns, A2, A).

node_under(n(_, _, _, _, U), U0, U1) :-
    append(U, U0, U1).

score_pack(Data, Node, Path, NCand, NNodes, Kids, Anc0, Counts) :-
    varnumbers(k('$VAR'(0), Path, Kids), k(K, Path1, Kids1)),
    score_pack_vars(Data, Node, K, Path1, NCand, NNodes, Kids1, Anc0, Counts).

%!  tilde_score_pack_vars_timed(+Data, +Node, ?Key, +Path, +Forest, +NCand, -Counts, -Seconds) is det.
%
%   As tilde_score_pack_timed/7 with the query's variables as Prolog
%   variables instead of '$VAR'(N) terms (the same variable wherever the
%   same number would be), Key the variable of '$VAR'(0), the example.

tilde_score_pack_vars_timed(Data, Node, K, Path, Forest, NCand, Counts, Seconds) :-
    get_time(T0),
    (   NCand =:= 0
    ->  Counts = []
    ;   must_be(list, Forest),
        number_forest(Forest, [1], 2, NNodes, Kids, Anc0, []),
        score_pack_vars(Data, Node, K, Path, NCand, NNodes, Kids, Anc0, Counts)
    ),
    get_time(T1),
    Seconds is T1 - T0.

score_pack_vars(Data, Node, K, Path1, NCand, NNodes, Kids1, Anc0, Counts) :-
    node_set(Data, Node, Pairs),
    n_classes(Data, NC),
    tilde_stored_conj(Data, K, Path1, PathGoal),
    resolve_goals(Kids1, Data, K, Kids2),
    keysort(Anc0, Anc1), pairs_values(Anc1, AncL),
    Anc =.. [anc|AncL],
    new_array(NCand, 0, Flag),
    NCnt is NCand * NC,
    new_array(NCnt, 0, Cnt),
    new_array(NNodes, 0, Stamp),
    new_array(NNodes, 0, Rem),
    node_totals(Kids2, NNodes, NCand, Tot),
    Pack = pack(Data, K, PathGoal, Kids2, Anc, Flag, Cnt, Stamp, Rem, Tot, NC),
    forall(member(Id-C, Pairs), pack_example(Pack, Id, C)),
    Cnt =.. [_|Flat],
    chunk(Flat, NC, Counts).

new_array(N, V, A) :-
    functor(A, a, N),
    forall(between(1, N, I), nb_setarg(I, A, V)).

chunk([], _, []) :- !.
chunk(L, N, [C|Cs]) :-
    length(C, N),
    append(C, Rest, L),
    chunk(Rest, N, Cs).

%   build_trie(+Items, +Ancestors, +J0, -J, -Nodes, -Anc, ?AncTail)
%   Items: I-Lits with Lits non-empty.  Nodes: n(J, Lit, Ends, Kids, Under)
%   with J the node number (the root is 1), Ends the candidates ending at
%   it, Under all candidates below it.  Anc: I-Ancestors pairs.
build_trie(Items, Ancs, J0, J, Nodes, Anc, AncT) :-
    findall(L-(I-Ls), member(I-[L|Ls], Items), Pairs),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    build_groups(Groups, Ancs, J0, J, Nodes, Anc, AncT).

build_groups([], _, J, J, [], A, A).
build_groups([L-Members|Gs], Ancs, J0, J, [n(J0, L, Ends, Kids, Under)|Ns], A0, A) :-
    Ancs1 = [J0|Ancs],
    findall(I, member(I-[], Members), Ends),
    findall(I-Ls, ( member(I-Ls, Members), Ls \== [] ), Deeper),
    pairs_keys(Members, Under0), sort(Under0, Under),
    (   Deeper == [] -> EA = Ancs ; EA = Ancs1 ),
    findall(I-EA, member(I, Ends), EndAnc),
    append(EndAnc, A1, A0),
    J1 is J0 + 1,
    (   Deeper == []
    ->  Kids = [], J2 = J1, A1 = A2
    ;   build_trie(Deeper, Ancs1, J1, J2, Kids, A1, A2)
    ),
    build_groups(Gs, Ancs, J2, J, Ns, A2, A).

%   resolve_goals(+Nodes, +Data, ?K, -Goals)
%   A trie node becomes l(Goal, Ends, Safe) (no literal below it: no count
%   of its own) or n(J, Goal, Ends, Kids, Under, Safe); Safe is `true` when
%   Goal is a lookup of example facts, which cannot raise an error.
resolve_goals([], _, _, []).
resolve_goals([n(J, L, E, Ks, U)|Ns], Data, K, [N1|Ns1]) :-
    tilde_stored(Data, K, L, S),
    (   tilde_fact_lookup(Data, S) -> Safe = true ; Safe = false ),
    (   Ks == []
    ->  N1 = l(Data:S, E, Safe)
    ;   resolve_goals(Ks, Data, K, Ks1),
        N1 = n(J, Data:S, E, Ks1, U, Safe)
    ),
    resolve_goals(Ns, Data, K, Ns1).

node_totals(Kids, NNodes, NCand, Tot) :-
    new_array(NNodes, 0, Tot),
    nb_setarg(1, Tot, NCand),
    set_totals(Kids, Tot).

set_totals([], _).
set_totals([l(_, _, _)|Ns], Tot) :-
    set_totals(Ns, Tot).
set_totals([n(J, _, _, Ks, U, _)|Ns], Tot) :-
    length(U, T),
    nb_setarg(J, Tot, T),
    set_totals(Ks, Tot),
    set_totals(Ns, Tot).

pack_example(pack(Data, K, PathGoal, Kids, Anc, Flag, Cnt, Stamp, Rem, Tot, NC), Id, C) :-
    St = st(Id, C, Anc, Flag, Cnt, Stamp, Rem, Tot, NC),
    \+ \+ ( K = Id,
            catch(( call(Data:PathGoal),
                    eval_nodes(Kids, St),
                    decided(1, St)
                  -> true
                  ;  true
                  ),
                  E,
                  not_covered(E, Data:PathGoal)) ).

eval_nodes([], _).
eval_nodes([N|Ns], St) :-
    eval_node(N, St),
    eval_nodes(Ns, St).

%   A leaf: its candidates are covered by the first solution of its goal.
%   An inner node: its goal's solutions are tried until every candidate
%   below it is decided.  The bindings of a goal are undone (\+ \+):
%   siblings share variable numbers.
eval_node(l(G, Ends, Safe), St) :-
    (   flagged(Ends, St)
    ->  true
    ;   Safe == true
    ->  (   \+ \+ call(G) -> mark_ends(Ends, St) ; true )
    ;   catch(( \+ \+ call(G) -> mark_ends(Ends, St) ; true ),
              E,
              ( not_covered(E, G), kill(Ends, St) ))
    ).
eval_node(n(J, G, Ends, Kids, Under, Safe), St) :-
    (   decided(J, St)
    ->  true
    ;   Safe == true
    ->  \+ \+ (   call(G),
                  mark_ends(Ends, St),
                  eval_nodes(Kids, St),
                  decided(J, St)
              ->  true
              ;   true
              )
    ;   \+ \+ catch(( call(G),
                      mark_ends(Ends, St),
                      eval_nodes(Kids, St),
                      decided(J, St)
                    -> true
                    ;  true
                    ),
                    E,
                    ( not_covered(E, G), kill(Under, St) ))
    ).

flagged([], _).
flagged([I|Is], St) :-
    St = st(Id, _, _, Flag, _, _, _, _, _),
    arg(I, Flag, Id),
    flagged(Is, St).

decided(J, st(Id, _, _, _, _, Stamp, Rem, _, _)) :-
    arg(J, Stamp, Id),
    arg(J, Rem, 0).

mark_ends([], _).
mark_ends([I|Is], St) :-
    St = st(Id, C, _, Flag, Cnt, _, _, _, NC),
    (   arg(I, Flag, Id)
    ->  true
    ;   nb_setarg(I, Flag, Id),
        P is (I - 1) * NC + C,
        arg(P, Cnt, V0), V1 is V0 + 1, nb_setarg(P, Cnt, V1),
        decide(I, St)
    ),
    mark_ends(Is, St).

%   kill(+Cands, +St): the undecided Cands are decided as not covered.
kill([], _).
kill([I|Is], St) :-
    St = st(Id, _, _, Flag, _, _, _, _, _),
    (   arg(I, Flag, Id)
    ->  true
    ;   nb_setarg(I, Flag, Id),
        decide(I, St)
    ),
    kill(Is, St).

decide(I, st(Id, _, Anc, _, _, Stamp, Rem, Tot, _)) :-
    arg(I, Anc, Js),
    dec_all(Js, Id, Stamp, Rem, Tot).

dec_all([], _, _, _, _).
dec_all([J|Js], Id, Stamp, Rem, Tot) :-
    (   arg(J, Stamp, Id)
    ->  arg(J, Rem, R0)
    ;   nb_setarg(J, Stamp, Id),
        arg(J, Tot, R0)
    ),
    R is R0 - 1,
    nb_setarg(J, Rem, R),
    dec_all(Js, Id, Stamp, Rem, Tot).

%!  tilde_score_per_candidate(+Data, +Node, +Path, +Candidates, -Counts) is det.
%
%   As tilde_score/5, proving `Path, Candidate` on its own for every
%   candidate and example (no query pack): the reference the pack is
%   checked and timed against.

tilde_score_per_candidate(Data, Node, Path, Cands, Counts) :-
    node_set(Data, Node, Pairs),
    n_classes(Data, NC),
    maplist(score_candidate(Data, Pairs, NC, Path), Cands, Counts).

score_candidate(Data, Pairs, NC, Path, Cand, Counts) :-
    append(Path, Cand, Lits0),
    varnumbers(k('$VAR'(0), Lits0), k(K, Lits)),
    tilde_stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        (   catch(count_covered(Data, Pairs, NC, Counts), E,
                  ( not_covered(E, Data:'$tilde_q'(K)), fail ))
        ->  true
        ;   count_covered_guarded(Data, Pairs, NC, Counts)
        ),
        erase(Ref)).

%   count_covered(+Data, +Pairs, +NClasses, -Counts)
%   The fast path: one error handler around the whole count.  A query
%   that raises an error on some example is recounted by
%   count_covered_guarded/4, where such an example is simply not covered.
count_covered(Data, Pairs, NC, Counts) :-
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(( member(Id-C, Pairs), \+ \+ Data:'$tilde_q'(Id) ), inc(Acc, C)),
    Acc =.. [_|Counts].

count_covered_guarded(Data, Pairs, NC, Counts) :-
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(( member(Id-C, Pairs), \+ \+ covered(Data:'$tilde_q'(Id)) ), inc(Acc, C)),
    Acc =.. [_|Counts].

%   covered(:Goal): Goal (a call into the data module: the background, the
%   examples or a program) succeeds; an error it raises means it does not,
%   and anything else leaves as the user code's (relnav_bridge:user_holds/1).
covered(Goal) :-
    relnav_bridge:user_holds(Goal).

%   not_covered(+E, :Goal): E, raised by Goal, decides "not covered" (the
%   caller goes on), or it is thrown on as the user code's (see
%   relnav_bridge:user_error_fails/2), so that neither a resource error nor a
%   term the background throws (say a forged relnav_error/5) is taken for
%   relnav's own; the bridge's own exceptions (limits, abort) pass unchanged.
not_covered(E, Goal) :-
    relnav_bridge:user_error_fails(E, Goal).

%!  tilde_score_timed(+Data, +Node, +Path, +Candidates, -Counts, -Seconds) is det.
%
%   As tilde_score/5; Seconds is the wall-clock time the counting took
%   inside Prolog (so that a caller can tell evaluation from bridge cost).

tilde_score_timed(Data, Node, Path, Cands, Counts, Seconds) :-
    get_time(T0),
    tilde_score(Data, Node, Path, Cands, Counts),
    get_time(T1),
    Seconds is T1 - T0.

%!  tilde_score_pack_timed(+Data, +Node, +Path, +Forest, +NCand, -Counts, -Seconds) is det.
%
%   As tilde_score_pack/6; Seconds as in tilde_score_timed/6.

tilde_score_pack_timed(Data, Node, Path, Forest, NCand, Counts, Seconds) :-
    get_time(T0),
    tilde_score_pack(Data, Node, Path, Forest, NCand, Counts),
    get_time(T1),
    Seconds is T1 - T0.

%!  tilde_split(+Data, +Node, +Path, +Cand, +Yes, +No, -Counts) is det.
%
%   Store the examples of Node for which Path+Cand succeeds as node Yes,
%   the others as node No; Counts = YesCounts-NoCounts.

tilde_split(Data, Node, Path, Cand, Yes, No, YC-NC) :-
    node_set(Data, Node, Pairs),
    append(Path, Cand, Lits0),
    varnumbers(k('$VAR'(0), Lits0), k(K, Lits)),
    tilde_stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        partition(covers(Data), Pairs, YP, NP),
        erase(Ref)),
    retractall(node_set(Data, Yes, _)), assertz(node_set(Data, Yes, YP)),
    retractall(node_set(Data, No, _)), assertz(node_set(Data, No, NP)),
    class_counts(Data, YP, YC),
    class_counts(Data, NP, NC).

covers(Data, Id-_) :- \+ \+ covered(Data:'$tilde_q'(Id)).

%!  tilde_free_nodes(+Data) is det.
%
%   Forget every node set of Data.

tilde_free_nodes(Data) :-
    retractall(node_set(Data, _, _)).

%!  tilde_classify(+Data, +Rules, +Ids, -Classes) is det.
%
%   Rules is a decision list: r(Lits, ClassIndex) with Lits in user form;
%   Classes has, for every Id, the class index of the first rule whose
%   literals succeed on example Id (0 when none does).

tilde_classify(Data, Rules, Ids, Classes) :-
    varnumbers(k('$VAR'(0), Rules), k(K, Rules1)),
    setup_call_cleanup(
        maplist(assert_rule(Data, K), Rules1, Refs),
        maplist(classify_one(Data), Ids, Classes),
        maplist(erase, Refs)).

assert_rule(Data, K, r(Lits, C), Ref) :-
    copy_term(K-Lits, K1-Lits1),
    tilde_stored_conj(Data, K1, Lits1, Body),
    assertz(Data:('$tilde_r'(K1, C) :- Body, !), Ref).

classify_one(Data, Id, C) :-
    (   covered(Data:'$tilde_r'(Id, C0)) -> C = C0 ; C = 0 ).

%!  tilde_leaf_bindings(+Data, +Node, +Path, +Options, -Scores) is det.
%
%   For a policy leaf Node with yes-path Path: Options is a list of
%   a(Action, PreLits), Action a term whose arguments are path variables or
%   fresh ones ('$VAR'(N)), PreLits the action's precondition (user form,
%   sharing variables with Action).  Scores has s(Hits, Alternatives) per
%   option: Hits is the number of the node's examples whose demonstrated
%   ground action (the example name) is among the distinct ground instances
%   of Action for which Path and PreLits hold; Alternatives the total number
%   of such instances over the node's examples.

tilde_leaf_bindings(Data, Node, Path, Options, Scores) :-
    node_set(Data, Node, Pairs),
    maplist(leaf_option(Data, Pairs, Path), Options, Scores).

leaf_option(Data, Pairs, Path, a(Action, Pre), s(Hits, Alts)) :-
    varnumbers(k('$VAR'(0), Path, Action, Pre), k(K, P1, A1, Pre1)),
    append(P1, Pre1, Lits),
    tilde_stored_conj(Data, K, Lits, Body),
    % once/1: a choice point left by the count would postpone the erase to the
    % end of the bridge call, and the next option's count would see this clause too
    setup_call_cleanup(
        assertz(Data:('$tilde_a'(K, A1) :- Body), Ref),
        once(foldl(leaf_example(Data), Pairs, 0-0, Hits-Alts)),
        erase(Ref)).

leaf_example(Data, Id-_, H0-A0, H-A) :-
    tilde_example(Data, Id, _, Demo),
    findall(X, covered(Data:'$tilde_a'(Id, X)), Xs0),
    sort(Xs0, Xs),
    length(Xs, NX),
    A is A0 + NX,
    (   memberchk(Demo, Xs) -> H is H0 + 1 ; H = H0 ).

%!  tilde_native_count(+Data, +Ids, +Conj, -Count) is det.
%
%   The benchmark's reference: one native aggregate_all/3 coverage query
%   of the literals Conj (user form) over the examples Ids.

tilde_native_count(Data, Ids, Lits0, Count) :-
    varnumbers(k('$VAR'(0), Lits0), k(K, Lits)),
    tilde_stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        aggregate_all(count, ( member(Id, Ids), \+ \+ Data:'$tilde_q'(Id) ), Count),
        erase(Ref)).

%!  tilde_program_classify(+Module, +Head, +Examples, -Classes) is det.
%
%   Run an exported program loaded into Module: for every fact list of
%   Examples, the first answer C of Module:Head(Facts, C), or `none`.

tilde_program_classify(M, Head, Exs, Cs) :-
    maplist(program_class(M, Head), Exs, Cs).

program_class(M, Head, Fs, C) :-
    G =.. [Head, Fs, C0],
    (   covered(M:G) -> C = C0 ; C = none ).

%!  tilde_program_classify_keys(+Module, +Target, +Examples, -Classes) is det.
%
%   Run a key-layout program loaded into Module.  Target is
%   target(Name, Arity, KeyPos, ClassPos); Examples a list of k(Key, Facts).
%   For each example its Facts are added to Module, the first answer C of
%   the target for Key is taken (or `none`), and the facts are removed.

tilde_program_classify_keys(M, Target, Exs, Cs) :-
    maplist(program_key_class(M, Target), Exs, Cs).

program_key_class(M, target(N, A, KP, CP), k(Key, Facts), C) :-
    functor(G, N, A),
    arg(KP, G, Key),
    arg(CP, G, C0),
    setup_call_cleanup(
        maplist(assert_fact(M), Facts, Refs),
        (   covered(M:G) -> C = C0 ; C = none ),
        maplist(erase, Refs)).

assert_fact(M, F, Ref) :-
    assertz(M:F, Ref).
