:- module(relnav_tilde_data,
          [ tilde_new_data/2,           % +Data, +Classes
            tilde_classes/2,            % +Data, -Classes
            tilde_add_examples/3,       % +Data, +Examples, -Ids
            tilde_add_examples_text/3,  % +Data, +Text, -Count
            tilde_order_classes/2,      % +Data, +Classes
            tilde_store_examples/3,     % +Data, +Examples, -Ids
            tilde_store_shared_fact/2,  % +Data, +Fact
            tilde_wipe_examples/1,      % +Data
            tilde_add_background/2,     % +Data, +Clauses
            tilde_add_clauses/2,        % +Data, +Clauses
            tilde_keyed/2,              % +Data, -Keyed
            tilde_example/4,            % +Data, ?Id, ?ClassIndex, ?Name
            tilde_examples/2,           % +Data, -Rows
            tilde_set_class/3,          % +Data, +Id, +Class
            tilde_class_index/3,        % +Data, +Class, -Index
            tilde_constants/4,          % +Data, +Name/Arity, +ArgPos, -Constants
            tilde_stored/4,             % +Data, ?Key, +UserLit, -StoredLit
            tilde_stored_conj/4,        % +Data, ?Key, +UserLits, -Conj
            tilde_fact_lookup/2,        % +Data, +StoredLit
            tilde_bg_clauses/2,         % +Data, -Clauses
            tilde_drop/1,               % +Data
            tilde_defined/2,            % +Data, -Preds
            tilde_foreign_literal/3,    % +Data, +Name, +Arity
            tilde_pred_info/3,          % +Data, -ExamplePreds, -BackgroundPreds
            tilde_example_facts/3       % +Data, +Ids, -FactLists
          ]).
/** <module> Learning-from-interpretations data sets for the tree learner

A *data set* lives in a data module Data (made by the bridge's
data_module/1).  Its examples are numbered 1..N once; every fact of example
Id is stored with Id as an extra first argument: the fact `worn(gear)` of
example 3 is stored as `Data:worn(3, gear)`.  Predicates stored that way are
*keyed*.  The name of example Id is the fact `Data:'$tilde_key'(Id, Name)`.
Background clauses are stored with the example number threaded through
every call of a keyed predicate (so `p(X) :- worn(X)` becomes
`p(K, X) :- worn(K, X)`; a clause calling no keyed predicate is stored
unchanged), calls made by the closures of library(apply)'s
meta-predicates included, however deeply closures nest
(`maplist(maplist(worn), Ls)` becomes `maplist(maplist(worn(K)), Ls)`).

Queries arrive in *user form*: the literals as written in the tree.
tilde_stored/4 translates a literal to stored form (example number added
to keyed literals; `'$key'(X)` binds X to the example's name).

The class labels are fixed by tilde_new_data/2, or, when it is given the
empty list, are the labels met while examples are stored, in order of first
appearance.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(varnumbers)).
:- use_module(relnav_read, [spec_pi/2, apply_closure/3]).
:- use_module(relnav_bridge, [data_module/1, add_module_facts/2, clear_module_facts/1]).

:- dynamic
    classes/2,                      % classes(Data, ClassList)
    open_classes/1,                 % open_classes(Data): labels added as met
    example/4,                      % example(Data, Id, ClassIndex, Name)
    n_examples/2,                   % n_examples(Data, N)
    keyed/2,                        % keyed(Data, Name/Arity)   (user arity)
    bg_pred/2.                      % bg_pred(Data, Name/Arity)  (stored arity)

%!  tilde_new_data(+Data, +Classes:list) is det.
%
%   Make Data an empty data set (a data module) whose class labels are
%   Classes, in order (class index = position, from 1).  With Classes = []
%   the labels are those of the examples, in order of first appearance.

tilde_new_data(Data, Classes) :-
    must_be(atom, Data),
    must_be(list(atomic), Classes),
    data_module(Data),
    tilde_drop(Data),
    dynamic(Data:'$tilde_key'/2),
    assertz(classes(Data, Classes)),
    (   Classes == [] -> assertz(open_classes(Data)) ; true ),
    assertz(n_examples(Data, 0)).

%!  tilde_classes(+Data, -Classes:list) is det.
%
%   Classes are the class labels of Data, in class-index order.

tilde_classes(Data, Cs) :-
    classes(Data, Cs).

%!  tilde_class_index(+Data, +Class, -Index:integer) is semidet.
%
%   Index is the position (from 1) of Class; for a data set with open
%   classes an unseen Class is added at the end.  Fails if Class is not a
%   class of a data set with fixed classes.

tilde_class_index(Data, Class, I) :-
    classes(Data, Cs),
    (   nth1(I0, Cs, Class)
    ->  I = I0
    ;   open_classes(Data), atomic(Class)
    ->  append(Cs, [Class], Cs1),
        retractall(classes(Data, _)),
        assertz(classes(Data, Cs1)),
        length(Cs1, I)
    ).

%!  tilde_add_examples(+Data, +Examples, -Ids) is det.
%
%   Add Examples, a list of e(Facts, Class) or e(Facts, Class, Name)
%   (Facts a list of ground facts; Name defaults to the position), to
%   Data; Ids are their new example numbers.  A Class that is not a class of
%   Data is a domain error.

tilde_add_examples(Data, Examples, Ids) :-
    must_be(list, Examples),
    findall(e(Name, Fs, C),
            ( nth1(I, Examples, E),
              (   E = e(Fs, C, Name) -> true ; E = e(Fs, C), Name = I ) ),
            Exs),
    forall(member(e(_, _, C), Exs),
           (   tilde_class_index(Data, C, _) -> true
           ;   classes(Data, Cs), domain_error(class_in(Cs), C)
           )),
    tilde_store_examples(Data, Exs, Ids).

%!  tilde_add_examples_text(+Data, +Text:string, -Count:integer) is det.
%
%   As tilde_add_examples/3 for the examples written as the text of one
%   Prolog list (relnav writes it from ground terms with its term writer, so
%   the text is parsed once and never crosses the bridge as a term); Count
%   is the number of examples added.  Syntax errors are raised as by
%   term_string/2.

tilde_add_examples_text(Data, Text, Count) :-
    must_be(string, Text),
    term_string(Examples, Text),
    must_be(list, Examples),
    tilde_add_examples(Data, Examples, Ids),
    length(Ids, Count).

%!  tilde_order_classes(+Data, +Classes:list) is det.
%
%   Make Classes the class labels of Data, in this order, from now on fixed
%   (as given to tilde_new_data/2): the class index of every example is
%   renumbered, its label unchanged.  A label of a stored example that is
%   not in Classes is a domain error.

tilde_order_classes(Data, Classes) :-
    must_be(list(atomic), Classes),
    classes(Data, Old),
    forall(( example(Data, _, CI, _), CI > 0, nth1(CI, Old, C) ),
           (   memberchk(C, Classes) -> true ; domain_error(class_in(Classes), C) )),
    findall(CI-NI, ( nth1(CI, Old, C), nth1(NI, Classes, C) ), Map),
    findall(example(Data, Id, NI, Name),
            ( retract(example(Data, Id, CI, Name)),
              (   CI =:= 0 -> NI = 0 ; memberchk(CI-NI, Map) ) ),
            Rows),
    maplist(assertz, Rows),
    retractall(classes(Data, _)),
    retractall(open_classes(Data)),
    assertz(classes(Data, Classes)).

%!  tilde_store_examples(+Data, +Examples, -Ids) is det.
%
%   Store Examples, a list of e(Name, Facts, Class), numbering them after
%   the examples already stored.  Class `'$none'` leaves the class open
%   (index 0) until tilde_set_class/3 sets it.

tilde_store_examples(Data, Exs, Ids) :-
    n_examples(Data, N0),
    foldl(store_example(Data), Exs, N0-Ids, N-[]),
    retractall(n_examples(Data, _)),
    assertz(n_examples(Data, N)).

store_example(Data, e(Name, Facts, Class), N0-[Id|Ids], Id-Ids) :-
    Id is N0 + 1,
    (   Class == '$none' -> CI = 0 ; tilde_class_index(Data, Class, CI) ),
    assertz(example(Data, Id, CI, Name)),
    assertz(Data:'$tilde_key'(Id, Name)),
    maplist(store_fact(Data, Id), Facts).

store_fact(Data, Id, F) :-
    must_be(callable, F),
    F =.. [N|Args],
    length(Args, A),
    (   keyed(Data, N/A)
    ->  true
    ;   A1 is A + 1,
        dynamic(Data:N/A1),
        assertz(keyed(Data, N/A))
    ),
    S =.. [N, Id|Args],
    assertz(Data:S).

%!  tilde_set_class(+Data, +Id, +Class) is semidet.
%
%   Give example Id the class Class; fails if Class is not a class.

tilde_set_class(Data, Id, Class) :-
    tilde_class_index(Data, Class, CI),
    retract(example(Data, Id, _, Name)),
    assertz(example(Data, Id, CI, Name)).

%!  tilde_wipe_examples(+Data) is det.
%
%   Forget every example of Data and its facts, keeping the background, the
%   keyed predicates and the classes.  The next example stored is number 1.

tilde_wipe_examples(Data) :-
    forall(( keyed(Data, N/A), A1 is A + 1, functor(H, N, A1),
             clause(Data:H, true, Ref), arg(1, H, K), integer(K) ),
           erase(Ref)),
    retractall(Data:'$tilde_key'(_, _)),
    retractall(example(Data, _, _, _)),
    retractall(n_examples(Data, _)),
    assertz(n_examples(Data, 0)).

%!  tilde_store_shared_fact(+Data, +Fact) is det.
%
%   Store Fact (a fact outside every example) as true in every example.

tilde_store_shared_fact(Data, F) :-
    functor(F, N, A),
    (   keyed(Data, N/A)
    ->  F =.. [N|Args], S =.. [N, _|Args]
    ;   S = F
    ),
    add_bg_clause(Data, S).

add_bg_clause(Data, C) :-
    (   C = (H :- _) -> true ; H = C ),
    functor(H, N, A),
    (   bg_pred(Data, N/A) -> true ; assertz(bg_pred(Data, N/A)) ),
    add_module_facts(Data, [C]).

%!  tilde_keyed(+Data, -Keyed:list) is det.
%
%   Keyed is the list of Name/Arity (user arity) of the keyed predicates.

tilde_keyed(Data, Keyed) :-
    findall(P, keyed(Data, P), Keyed).

%!  tilde_example(+Data, ?Id, ?ClassIndex, ?Name) is nondet.
%
%   Example Id of Data has class ClassIndex (0: not yet known) and Name.

tilde_example(Data, Id, C, Name) :-
    example(Data, Id, C, Name).

%!  tilde_examples(+Data, -Rows) is det.
%
%   Rows is the list of ex(Id, ClassIndex, Name) of all examples.

tilde_examples(Data, Rows) :-
    findall(ex(Id, C, N), example(Data, Id, C, N), Rows).

%!  tilde_add_background(+Data, +Clauses) is det.
%
%   Add background Clauses (terms with variables as '$VAR'(Name), one
%   variable scope per clause) to Data, threading the example number through
%   calls of keyed predicates.  Call after the examples are stored.
%   Clauses may hold the declarations tilde_load_bg/3 returns, which are
%   not run: a predicate declared `:- dynamic` and given no clauses is
%   defined in Data without clauses; `discontiguous`, `use_module` and
%   `ensure_loaded` declarations change nothing.

tilde_add_background(Data, Terms0) :-
    must_be(list, Terms0),
    maplist([C0, C]>>(varnumbers_names(C0, C, _)), Terms0, Terms),
    partition([T]>>(T = (:- _)), Terms, Decls, Clauses),
    maplist(background_declaration, Decls),
    findall(N/A, ( member(C, Clauses), clause_head(C, H), functor(H, N, A) ), Own),
    forall(( member((:- dynamic(Spec)), Decls), spec_pi(Spec, PI),
             \+ memberchk(PI, Own), \+ keyed(Data, PI) ),
           relnav_bridge:own_predicate(Data, PI)),
    tilde_add_clauses(Data, Clauses).

background_declaration((:- D)) :-
    (   nonvar(D), functor(D, N, A),
        memberchk(N/A, [(dynamic)/1, (discontiguous)/1, use_module/1, use_module/2, ensure_loaded/1])
    ->  true
    ;   domain_error(background_clause, (:- D))
    ).

%!  tilde_add_clauses(+Data, +Clauses) is det.
%
%   As tilde_add_background/2, for clauses with ordinary variables.  A
%   predicate whose clauses call a keyed predicate becomes keyed itself.

tilde_add_clauses(Data, Clauses) :-
    keyed_fixpoint(Data, Clauses),
    maplist(thread_clause(Data), Clauses, Threaded),
    forall(member(C, Threaded), add_bg_clause(Data, C)).

clause_head((H :- _), H) :- !.
clause_head(H, H).

keyed_fixpoint(Data, Clauses) :-
    (   member(C, Clauses),
        clause_head(C, H), functor(H, N, A),
        \+ keyed(Data, N/A),
        C = (_ :- B),
        body_calls_keyed(Data, B)
    ->  assertz(keyed(Data, N/A)),
        A1 is A + 1,
        dynamic(Data:N/A1),
        keyed_fixpoint(Data, Clauses)
    ;   true
    ).

body_calls_keyed(Data, B) :-
    body_goal(B, G),
    callable(G), functor(G, N, A),
    keyed(Data, N/A), !.

body_goal(V, _) :- var(V), !, fail.
body_goal((A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A ; B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal('|'(A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A -> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A *-> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(\+ A, G) :- !, body_goal(A, G).
body_goal(findall(_, A, _), G) :- !, body_goal(A, G).
body_goal(forall(A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(aggregate_all(_, A, _), G) :- !, body_goal(A, G).
body_goal(M, G) :- apply_closure(M, C, G1), callable(C), G1 \== none, !, body_goal(G1, G).
body_goal(G, G).

thread_clause(Data, (H :- B), (H1 :- B1)) :- !,
    thread_goal(Data, K, H, H1),
    thread_body(Data, K, B, B1).
thread_clause(Data, H, H1) :-
    thread_goal(Data, _, H, H1).

thread_goal(Data, K, G, G1) :-
    callable(G), functor(G, N, A), keyed(Data, N/A), !,
    G =.. [N|Args],
    G1 =.. [N, K|Args].
thread_goal(_, _, G, G).

thread_body(_, _, V, V) :- var(V), !.
thread_body(D, K, (A, B), (A1, B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, (A ; B), (A1 ; B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, '|'(A, B), '|'(A1, B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, (A -> B), (A1 -> B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, (A *-> B), (A1 *-> B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, \+ A, \+ A1) :- !, thread_body(D, K, A, A1).
thread_body(D, K, findall(T, A, L), findall(T, A1, L)) :- !, thread_body(D, K, A, A1).
thread_body(D, K, forall(A, B), forall(A1, B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, aggregate_all(S, A, R), aggregate_all(S, A1, R)) :- !, thread_body(D, K, A, A1).
thread_body(D, K, M, M1) :-
    apply_closure(M, C, G), callable(C), G \== none,
    thread_closure(D, K, C, G, C1), !,
    M =.. [MN, _|MArgs],
    M1 =.. [MN, C1|MArgs].
thread_body(D, K, G, G1) :- thread_goal(D, K, G, G1).

% thread_closure(+Data, +K, +Closure, +Call, -Closure1): Call is Closure with
% its extra arguments (fresh variables) added; Closure1 is Closure with K
% threaded into the keyed calls Call makes, found as thread_body/4 threads
% Call itself, so a closure inside a closure (`maplist(maplist(job(C)), Ls)`)
% reaches the example's facts as a flat one does.  Fails if Call calls no
% keyed predicate (the closure stays as written).
thread_closure(D, K, C, G, C1) :-
    thread_body(D, K, G, G1),
    G1 \== G,
    G =.. [_|GArgs],
    G1 =.. [N1|G1Args],
    C =.. [_|CArgs],
    length(GArgs, GA),
    length(CArgs, CA),
    Extra is GA - CA,
    length(Xs, Extra),
    append(_, Xs, GArgs),
    length(Xs1, Extra),
    append(C1Args, Xs1, G1Args),
    Xs1 == Xs,
    C1 =.. [N1|C1Args].

%!  tilde_bg_clauses(+Data, -Clauses:list) is det.
%
%   Clauses are the background clauses of Data as stored, each as
%   c(Head, Body, Keyed): Keyed is `true` if Head is a keyed predicate
%   (its first argument the example number), else `false`.

tilde_bg_clauses(Data, Clauses) :-
    findall(c(H, B, Keyed),
            ( bg_pred(Data, N/A1),
              \+ sub_atom(N, 0, _, _, '$'),
              functor(H, N, A1),
              clause(Data:H, B),
              (   A is A1 - 1, keyed(Data, N/A)
              ->  arg(1, H, K), \+ integer(K),  % not an example's fact
                  Keyed = true
              ;   Keyed = false
              )
            ),
            Clauses).

%!  tilde_constants(+Data, +Name/Arity, +ArgPos, -Constants) is det.
%
%   Constants is the sorted list of ground values at argument ArgPos (user
%   form, from 1) of the facts/clauses of Name/Arity over all examples.

tilde_constants(Data, N/A, P, Cs) :-
    functor(G, N, A),
    tilde_stored(Data, _, G, S),
    findall(X, ( relnav_bridge:user_holds(Data:S), arg(P, G, X), ground(X) ), Xs),
    sort(Xs, Cs).

%!  tilde_stored(+Data, ?Key, +UserLit, -StoredLit) is det.
%
%   StoredLit is the literal UserLit as stored for the example numbered Key:
%   Key added as first argument of a keyed literal; `'$key'(X)` binds X to
%   the example's name.

tilde_stored(Data, K, G, S) :-
    stored(Data, K, G, S).

stored(_, K, '$key'(X), '$tilde_key'(K, X)) :- !.
stored(Data, K, G, S) :-
    compound(G), functor(G, N, A), keyed(Data, N/A), !,
    G =.. [N|Args], S =.. [N, K|Args].
stored(Data, K, G, S) :-
    atom(G), keyed(Data, G/0), !,
    S =.. [G, K].
stored(_, _, G, G).

%!  tilde_fact_lookup(+Data, +StoredLit) is semidet.
%
%   StoredLit (stored form) looks up example facts only: its predicate is
%   keyed and has no background clauses, or it is an example's name; such
%   a call cannot raise an error.

tilde_fact_lookup(_, '$tilde_key'(_, _)) :- !.
tilde_fact_lookup(Data, S) :-
    compound(S),
    functor(S, N, A1),
    A is A1 - 1,
    keyed(Data, N/A),
    \+ bg_pred(Data, N/A1).

%!  tilde_stored_conj(+Data, ?Key, +UserLits:list, -Conj) is det.
%
%   Conj is the conjunction of UserLits in stored form (`true` if empty).

tilde_stored_conj(Data, K, Lits, Conj) :-
    maplist(stored(Data, K), Lits, Ss),
    list_conj(Ss, Conj).

list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :- list_conj(Gs, C).

%!  tilde_drop(+Data) is det.
%
%   Forget data set Data: its examples, node sets and stored facts.

tilde_drop(Data) :-
    forall(( keyed(Data, N/A), A1 is A + 1, functor(H, N, A1) ),
           retractall(Data:H)),
    (   current_predicate(Data:'$tilde_key'/2)
    ->  retractall(Data:'$tilde_key'(_, _))
    ;   true
    ),
    clear_module_facts(Data),
    retractall(example(Data, _, _, _)),
    retractall(keyed(Data, _)),
    retractall(bg_pred(Data, _)),
    retractall(classes(Data, _)),
    retractall(open_classes(Data)),
    retractall(n_examples(Data, _)).

%!  tilde_defined(+Data, -Preds) is det.
%
%   Preds lists Name/Arity (user form) of every predicate with facts or
%   clauses in Data (keyed ones with their user arity).

tilde_defined(Data, Preds) :-
    findall(N/A,
            ( current_predicate(Data:N/A0), \+ sub_atom(N, 0, _, _, '$'),
              functor(H, N, A0),
              \+ predicate_property(Data:H, imported_from(_)),
              (   A0 > 0, A is A0 - 1, keyed(Data, N/A) -> true ; A = A0 )
            ),
            Ps0),
    sort(Ps0, Preds).

%!  tilde_foreign_literal(+Data, +Name, +Arity) is semidet.
%
%   Name/Arity (user form) has no facts or clauses of Data's own (keyed or
%   not) but names a built-in, a library predicate or a predicate Data
%   imports: a refinement literal of it would run that predicate (shell/1,
%   maplist/2, ...) rather than look anything up in the data.

tilde_foreign_literal(Data, N, A) :-
    \+ keyed(Data, N/A),
    functor(H, N, A),
    \+ ( current_predicate(Data:N/A),
          \+ predicate_property(Data:H, imported_from(_)) ),
    (   predicate_property(Data:H, imported_from(_))
    ->  true
    ;   predicate_property(system:H, defined)
    ->  true
    ;   catch('$find_library'(_, N, A, _, _), _, fail)
    ).

%!  tilde_pred_info(+Data, -ExamplePreds, -BackgroundPreds) is det.
%
%   ExamplePreds: keyed predicates with facts of examples (Name/Arity, user
%   form); BackgroundPreds: predicates with background clauses
%   (Name/Arity as stored).

tilde_pred_info(Data, Ex, Bg) :-
    findall(N/A, ( keyed(Data, N/A), A1 is A + 1, functor(H, N, A1),
                   \+ \+ ( clause(Data:H, true), arg(1, H, K), integer(K) ) ), Ex0),
    sort(Ex0, Ex),
    findall(P, ( bg_pred(Data, P), P = N/_, \+ sub_atom(N, 0, _, _, '$') ), Bg0),
    sort(Bg0, Bg).

%!  tilde_example_facts(+Data, +Ids, -FactLists) is det.
%
%   FactLists has, for every example Id, the list of its facts as written
%   (user form, without the example number).

tilde_example_facts(Data, Ids, Lists) :-
    findall(N/A1, ( keyed(Data, N/A), A1 is A + 1 ), Ps),
    maplist(example_facts(Data, Ps), Ids, Lists).

%   A background fact of a keyed predicate (stored with a variable for the
%   example) unifies with every example's number: it is not the example's.
example_facts(Data, Ps, Id, Facts) :-
    findall(F, ( member(N/A1, Ps), functor(S, N, A1), arg(1, S, Id),
                 clause(Data:S, true, Ref),
                 clause(Data:Own, true, Ref), arg(1, Own, K), integer(K),
                 S =.. [N, _|Args], F =.. [N|Args] ), Facts).
