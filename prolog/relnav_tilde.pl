:- module(relnav_tilde,
          [ tilde_new_data/2,           % +Data, +Classes
            tilde_load_kb/4,            % +File, +Data, +Target, -Info
            tilde_add_examples/3,       % +Data, +Examples, -Ids
            tilde_add_background/2,     % +Data, +Clauses
            tilde_load_bg/2,            % +File, +Data
            tilde_keyed/2,              % +Data, -Keyed
            tilde_examples/2,           % +Data, -Rows
            tilde_constants/4,          % +Data, +Name/Arity, +ArgPos, -Constants
            tilde_set_node/3,           % +Data, +Node, +Ids
            tilde_node_counts/3,        % +Data, +Node, -Counts
            tilde_score/5,              % +Data, +Node, +Path, +Candidates, -Counts
            tilde_score_timed/6,        % +Data, +Node, +Path, +Candidates, -Counts, -Seconds
            tilde_split/7,              % +Data, +Node, +Path, +Cand, +Yes, +No, -YesNoCounts
            tilde_free_nodes/1,         % +Data
            tilde_classify/4,           % +Data, +Rules, +Ids, -Classes
            tilde_leaf_bindings/5,      % +Data, +Node, +Path, +Options, -Scores
            tilde_native_count/4,       % +Data, +Ids, +Conj, -Count
            tilde_thread_clauses/3,     % +Data, +Ex, -Texts
            tilde_clause_text/2,        % +Clause, -Text
            tilde_read_settings/2,      % +File, -Terms
            tilde_drop/1,               % +Data
            tilde_defined/2,            % +Data, -Preds
            tilde_pred_info/3,          % +Data, -ExamplePreds, -BackgroundPreds
            tilde_program_classify/4,   % +Module, +Head, +Examples, -Classes
            tilde_clause_texts/2,       % +Clauses, -Texts
            tilde_example_facts/3       % +Data, +Ids, -FactLists
          ]).
/** <module> Coverage counting for relational decision trees (TILDE)

A *data set* lives in a data module Data (made by the bridge's
data_module/1).  Its examples are numbered 1..N once; every fact of example
Id is stored with Id as an extra first argument: the fact `worn(gear)` of
example 3 is stored as `Data:worn(3, gear)`.  Predicates stored that way are
*keyed*.  Background clauses are stored with the example key threaded
through every call of a keyed predicate (so `p(X) :- worn(X)` becomes
`p(K, X) :- worn(K, X)`; a clause calling no keyed predicate is stored
unchanged).

Queries arrive in *user form*: the literals as written in the tree, with
variables numbered as '$VAR'(N) (N >= 1; '$VAR'(0) is the example key).
They are translated to stored form (key added to the keyed literals),
compiled once into a temporary clause and run for every example of a node.

A *node* is a subset of the examples kept here (node_set/3, a list of
Id-ClassIndex pairs) so that Python refers to it by an integer only.  One
call of tilde_score/5 scores every candidate refinement of a node: for each
it returns the number of the node's examples per class for which
`Path, Candidate` succeeds.

Errors about input files are thrown as relnav_error/5 (see relnav_read)
naming file and line.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(varnumbers)).
:- use_module(library(ordsets)).
:- use_module(relnav_read, [read_data_file/3, data_error/4]).

:- op(200, fy, +-).                 % ACE mode symbols, local to this module
:- op(200, fy, -+).
:- op(200, fy, #).

:- dynamic
    classes/2,                      % classes(Data, ClassList)
    example/4,                      % example(Data, Id, ClassIndex, Name)
    n_examples/2,                   % n_examples(Data, N)
    keyed/2,                        % keyed(Data, Name/Arity)   (user arity)
    node_set/3.                     % node_set(Data, Node, Pairs)

%!  tilde_new_data(+Data, +Classes:list) is det.
%
%   Make Data an empty data set (a data module) whose class labels are
%   Classes, in order (class index = position, from 1).

tilde_new_data(Data, Classes) :-
    must_be(atom, Data),
    must_be(list(atomic), Classes),
    relnav_bridge:data_module(Data),
    tilde_drop(Data),
    assertz(classes(Data, Classes)),
    assertz(n_examples(Data, 0)).

class_index(Data, Class, I) :-
    classes(Data, Cs),
    nth1(I, Cs, Class), !.

%!  tilde_load_kb(+File, +Data, +Target, -Info) is det.
%
%   Load the examples of an ACE knowledge base File into Data (made by
%   tilde_new_data/2).  Both ACE layouts:
%
%     - models: `begin(model(K)). ... end(model(K)).`, the class a bare atom
%       of classes/1 inside (or a Target fact);
%     - keys: every fact has the example key as its first argument; the
%       Target fact gives the class.
%
%   Target is `none` or `target(Name, Arity, KeyPos, ClassPos)` (from
%   predict/1).  Info = info(Layout, NExamples, NFacts).

tilde_load_kb(File, Data, Target, info(Layout, N, NF)) :-
    read_data_file(File, [facts_only(true)], Terms0),
    maplist(unbind, Terms0, Terms),
    (   Terms == []
    ->  end_line(File, EL),
        throw(relnav_error(input, File, EL, "the knowledge base contains no examples (no facts at all, up to the end of the file)", ""))
    ;   true
    ),
    (   memberchk(t(begin(model(_)), _, _), Terms)
    ->  Layout = models,
        models(Terms, File, Data, Target, none, Exs, Outside)
    ;   Layout = keys,
        keys_examples(Terms, File, Data, Target, Exs),
        Outside = []
    ),
    (   Exs == []
    ->  end_line(File, EL),
        throw(relnav_error(input, File, EL, "the knowledge base contains no examples (up to the end of the file)", ""))
    ;   true
    ),
    store_examples(Data, Exs, _),
    forall(member(F, Outside), store_shared_fact(Data, F)),
    aggregate_all(sum(L), (member(e(_, Fs, _), Exs), length(Fs, L)), NF0),
    length(Outside, NO),
    NF is NF0 + NO,
    length(Exs, N).

%   end_line(+File, -Line): the number of the file's last line (at least 1),
%   the place named by errors about something missing from the whole file.
end_line(File, Line) :-
    read_file_to_string(File, Text, [encoding(utf8)]),
    split_string(Text, "\n", "", Parts),
    length(Parts, N0),
    (   sub_string(Text, _, 1, 0, "\n") -> N1 is N0 - 1 ; N1 = N0 ),
    Line is max(1, N1).

unbind(t(T0, L, X), t(T, L, X)) :-
    varnumbers_names(T0, T1, _),
    varnumbers(T1, 0, T).

%   models(+Terms, +File, +Data, +Target, +Open, -Examples, -Outside)
%   Open is none or open(Key, Line, Facts, Class).
models([], File, _, _, Open, [], []) :- !,
    (   Open = open(K, Line, _, _)
    ->  format(string(Msg), "unterminated model: begin(model(~q)) has no end(model(~q))", [K, K]),
        throw(relnav_error(input, File, Line, Msg, ""))
    ;   true
    ).
models([t(T, Line, Text)|Ts], File, Data, Target, Open, Exs, Out) :-
    (   T = begin(model(K))
    ->  (   Open = open(K0, L0, _, _)
        ->  data_error(File, Line, "begin(model(~q)) inside model ~q (begun at line ~w, not ended)"-[K, K0, L0], T)
        ;   models(Ts, File, Data, Target, open(K, Line, [], none), Exs, Out)
        )
    ;   T = end(model(K))
    ->  (   Open = open(K0, L0, Fs, Class)
        ->  (   K0 == K
            ->  true
            ;   data_error(File, Line, "end(model(~q)) closes model ~q"-[K, K0], T)
            ),
            (   Class == none
            ->  data_error(File, L0, "model ~q has no class (a bare atom of classes/1)"-[K], begin(model(K)))
            ;   true
            ),
            reverse(Fs, Facts),
            Exs = [e(K, Facts, Class)|Exs1],
            models(Ts, File, Data, Target, none, Exs1, Out)
        ;   data_error(File, Line, "end(model(~q)) without begin(model(~q))"-[K, K], T)
        )
    ;   Open = open(K, L0, Fs, Class)
    ->  model_fact(T, Line, Text, File, Data, Target, Fs, Class, Fs1, Class1),
        models(Ts, File, Data, Target, open(K, L0, Fs1, Class1), Exs, Out)
    ;   Out = [T|Out1],
        models(Ts, File, Data, Target, Open, Exs, Out1)
    ).

model_fact(T, Line, _, File, Data, Target, Fs, Class0, Fs1, Class) :-
    atom(T), !,
    classes(Data, Cs),
    (   memberchk(T, Cs)
    ->  Fs1 = Fs,
        (   Class0 == none
        ->  Class = T
        ;   data_error(File, Line, "second class ~q in one model (already ~q)"-[T, Class0], T)
        )
    ;   Target \== none
    ->  Fs1 = [T|Fs], Class = Class0           % a propositional fact
    ;   data_error(File, Line, "class ~q is not in classes/1 ~q"-[T, Cs], T)
    ).
model_fact(T, Line, _, File, Data, target(N, A, _, CP), Fs, Class0, Fs, Class) :-
    functor(T, N, A), !,
    arg(CP, T, C),
    classes(Data, Cs),
    (   memberchk(C, Cs) -> true
    ;   data_error(File, Line, "class ~q is not in classes/1 ~q"-[C, Cs], T)
    ),
    (   Class0 == none -> Class = C
    ;   data_error(File, Line, "second class ~q in one model (already ~q)"-[C, Class0], T)
    ).
model_fact(T, _, _, _, _, _, Fs, Class, [T|Fs], Class).

keys_examples(Terms, File, Data, Target, Exs) :-
    (   Target = target(N, A, KP, CP)
    ->  true
    ;   Terms = [t(_, L1, X1)|_],
        throw(relnav_error(input, File, L1, "the knowledge base contains no examples: no begin(model(_)) in it, and the settings declare no predict/1 target for the key layout", X1))
    ),
    classes(Data, Cs),
    findall(K-(C-Line), ( member(t(T, Line, _), Terms), functor(T, N, A),
                          arg(KP, T, K), arg(CP, T, C) ), Targets),
    (   Targets == []
    ->  end_line(File, EL),
        format(string(Msg), "the knowledge base contains no examples: no ~w/~w facts (the predict/1 target of the key layout) up to the end of the file", [N, A]),
        throw(relnav_error(input, File, EL, Msg, ""))
    ;   true
    ),
    forall(member(_-(C-Line), Targets),
           (   memberchk(C, Cs) -> true
           ;   data_error(File, Line, "class ~q is not in classes/1 ~q"-[C, Cs], C)
           )),
    check_unique_keys(Targets, File),
    pairs_keys(Targets, Keys),
    list_to_ord_set(Keys, KeySet),
    empty_assoc_facts(KeySet, Assoc0),
    foldl(key_fact(File, N/A, KeySet), Terms, Assoc0, Assoc),
    findall(e(K, Facts, C),
            ( member(K-(C-_), Targets), get_assoc(K, Assoc, Rev), reverse(Rev, Facts) ),
            Exs).

check_unique_keys(Targets, File) :-
    msort(Targets, Sorted),
    (   append(_, [K-(_-_), K-(_-L2)|_], Sorted)
    ->  data_error(File, L2, "two target facts for example key ~q"-[K], K)
    ;   true
    ).

empty_assoc_facts(Keys, Assoc) :-
    findall(K-[], member(K, Keys), Pairs),
    list_to_assoc(Pairs, Assoc).

key_fact(File, N/A, _KeySet, t(T, Line, _), A0, A1) :-
    (   functor(T, N, A)
    ->  A1 = A0
    ;   compound(T), arg(1, T, K), get_assoc(K, A0, Fs)
    ->  put_assoc(K, A0, [T|Fs], A1)
    ;   compound(T)
    ->  arg(1, T, K),
        data_error(File, Line, "fact is missing its example key: first argument ~q is not the key of any ~w/~w example"-[K, N, A], T)
    ;   data_error(File, Line, "fact is missing its example key (an atom, but the key layout needs the key as first argument)"-[], T)
    ).

%!  tilde_add_examples(+Data, +Examples, -Ids) is det.
%
%   Add Examples, a list of e(Facts, Class) or e(Facts, Class, Name)
%   (Facts a list of ground facts; Name defaults to the position), to
%   Data; Ids are their new example numbers.

tilde_add_examples(Data, Examples, Ids) :-
    must_be(list, Examples),
    findall(e(Name, Fs, C),
            ( nth1(I, Examples, E),
              (   E = e(Fs, C, Name) -> true ; E = e(Fs, C), Name = I ) ),
            Exs),
    forall(member(e(_, _, C), Exs),
           (   class_index(Data, C, _) -> true
           ;   classes(Data, Cs), domain_error(class_in(Cs), C)
           )),
    store_examples(Data, Exs, Ids).

store_examples(Data, Exs, Ids) :-
    n_examples(Data, N0),
    foldl(store_example(Data), Exs, N0-Ids, N-[]),
    retractall(n_examples(Data, _)),
    assertz(n_examples(Data, N)).

store_example(Data, e(Name, Facts, Class), N0-[Id|Ids], Id-Ids) :-
    Id is N0 + 1,
    class_index(Data, Class, CI),
    assertz(example(Data, Id, CI, Name)),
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

store_shared_fact(Data, F) :-
    functor(F, N, A),
    (   keyed(Data, N/A)
    ->  F =.. [N|Args], S =.. [N, _|Args]
    ;   S = F
    ),
    relnav_bridge:add_module_facts(Data, [S]).

%!  tilde_keyed(+Data, -Keyed:list) is det.
%
%   Keyed is the list of Name/Arity (user arity) of the keyed predicates.

tilde_keyed(Data, Keyed) :-
    findall(P, keyed(Data, P), Keyed).

%!  tilde_examples(+Data, -Rows) is det.
%
%   Rows is the list of ex(Id, ClassIndex, Name) of all examples.

tilde_examples(Data, Rows) :-
    findall(ex(Id, C, N), example(Data, Id, C, N), Rows).

%!  tilde_add_background(+Data, +Clauses) is det.
%
%   Add background Clauses (terms with variables as '$VAR'(Name), one
%   variable scope per clause) to Data, threading the example key through
%   calls of keyed predicates.  Call after the examples are stored.

tilde_add_background(Data, Clauses0) :-
    must_be(list, Clauses0),
    maplist([C0, C]>>(varnumbers_names(C0, C, _)), Clauses0, Clauses),
    add_bg(Data, Clauses).

add_bg(Data, Clauses) :-
    keyed_fixpoint(Data, Clauses),
    maplist(thread_clause(Data), Clauses, Threaded),
    forall(member(C, Threaded), relnav_bridge:add_module_facts(Data, [C])).

%!  tilde_load_bg(+File, +Data) is det.
%
%   Read background File (clauses allowed, bodies may call the file's own
%   predicates, the keyed predicates and safe built-ins) and add it to Data
%   as tilde_add_background/2 does.

tilde_load_bg(File, Data) :-
    read_data_file(File, [facts_only(false), check_bodies(false)], Terms0),
    findall(N/A, ( member(t(T, _, _), Terms0), clause_head(T, H), functor(H, N, A) ), Own),
    tilde_keyed(Data, Keyed),
    append(Own, Keyed, Allowed),
    read_data_file(File, [facts_only(false), allowed(Allowed)], Terms1),
    maplist(unbind, Terms1, Terms),
    findall(C, member(t(C, _, _), Terms), Clauses),
    add_bg(Data, Clauses).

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
body_goal((A -> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal((A *-> B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(\+ A, G) :- !, body_goal(A, G).
body_goal(findall(_, A, _), G) :- !, body_goal(A, G).
body_goal(forall(A, B), G) :- !, ( body_goal(A, G) ; body_goal(B, G) ).
body_goal(aggregate_all(_, A, _), G) :- !, body_goal(A, G).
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
thread_body(D, K, (A -> B), (A1 -> B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, (A *-> B), (A1 *-> B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, \+ A, \+ A1) :- !, thread_body(D, K, A, A1).
thread_body(D, K, findall(T, A, L), findall(T, A1, L)) :- !, thread_body(D, K, A, A1).
thread_body(D, K, forall(A, B), forall(A1, B1)) :- !, thread_body(D, K, A, A1), thread_body(D, K, B, B1).
thread_body(D, K, aggregate_all(S, A, R), aggregate_all(S, A1, R)) :- !, thread_body(D, K, A, A1).
thread_body(D, K, G, G1) :- thread_goal(D, K, G, G1).

%!  tilde_thread_clauses(+Data, +Ex, -Texts) is det.
%
%   Texts are the background clauses of Data (those the bridge added) as
%   clause text for an exported program, with the example key replaced by
%   the variable named Ex: keyed example facts are looked up in the list Ex
%   with tilde_fact/2, background clauses are threaded with Ex.

tilde_thread_clauses(Data, Ex, Texts) :-
    findall(Text,
            ( relnav_bridge:owned(Data, N/A1),
              \+ sub_atom(N, 0, _, _, '$'),
              functor(H, N, A1),
              clause(Data:H, B),
              (   keyed_head(Data, H)
              ->  arg(1, H, K), \+ integer(K), ExName = Ex
              ;   ExName = ''
              ),
              tilde_clause_text_ex((H :- B), ExName, Text)
            ),
            Texts).

keyed_head(Data, H) :-
    functor(H, N, A1), A is A1 - 1, keyed(Data, N/A).

%!  tilde_clause_text(+Clause, -Text) is det.
%
%   Text is Clause written on one line, quoted, ending in a full stop;
%   variables named A, B, ... and `_` for singletons.

tilde_clause_text(Clause0, Text) :-
    varnumbers_names(Clause0, Clause, _),
    tilde_clause_text_ex(Clause, '', Text).

tilde_clause_text_ex(Clause, Ex, Text) :-
    copy_term(Clause, C),
    (   Ex \== '', C = (H :- _), compound(H), arg(1, H, V), var(V)
    ->  term_variables(C, _),
        occurrences_of_var(V, C, NV),
        (   NV > 1 -> V = '$VAR'(Ex) ; V = '$VAR'('_') )
    ;   true
    ),
    numbervars(C, 0, _, [singletons(true)]),
    (   C = (H1 :- true)
    ->  format(string(Text), "~W.", [H1, [quoted(true), numbervars(true), spacing(next_argument)]])
    ;   C = (H1 :- B1)
    ->  conj_list(B1, Gs),
        maplist([G, S]>>format(string(S), "~W", [G, [quoted(true), numbervars(true), spacing(next_argument), priority(999)]]), Gs, Ss),
        atomic_list_concat(Ss, ', ', BT),
        format(string(Text), "~W :- ~w.", [H1, [quoted(true), numbervars(true), spacing(next_argument)], BT])
    ;   format(string(Text), "~W.", [C, [quoted(true), numbervars(true), spacing(next_argument)]])
    ).

conj_list((A, B), L) :- !, conj_list(A, LA), conj_list(B, LB), append(LA, LB, L).
conj_list(G, [G]).

%!  tilde_constants(+Data, +Name/Arity, +ArgPos, -Constants) is det.
%
%   Constants is the sorted list of ground values at argument ArgPos (user
%   form, from 1) of the facts/clauses of Name/Arity over all examples.

tilde_constants(Data, N/A, P, Cs) :-
    functor(G, N, A),
    stored(Data, _, G, S),
    findall(X, ( catch(Data:S, error(_, _), fail), arg(P, G, X), ground(X) ), Xs),
    sort(Xs, Cs).

%   stored(+Data, ?Key, +UserLit, -StoredLit)
stored(Data, K, '$key'(X), relnav_tilde:example(Data, K, _, X)) :- !.
stored(Data, K, G, S) :-
    compound(G), functor(G, N, A), keyed(Data, N/A), !,
    G =.. [N|Args], S =.. [N, K|Args].
stored(Data, K, G, S) :-
    atom(G), keyed(Data, G/0), !,
    S =.. [G, K].
stored(_, _, G, G).

stored_conj(Data, K, Lits, Conj) :-
    maplist(stored(Data, K), Lits, Ss),
    list_conj(Ss, Conj).

list_conj([], true).
list_conj([G], G) :- !.
list_conj([G|Gs], (G, C)) :- list_conj(Gs, C).

%!  tilde_set_node(+Data, +Node, +Ids) is det.
%
%   Node (an integer chosen by the caller) is the set of examples Ids.

tilde_set_node(Data, Node, Ids) :-
    must_be(list(integer), Ids),
    findall(Id-C, ( member(Id, Ids), example(Data, Id, C, _) ), Pairs),
    retractall(node_set(Data, Node, _)),
    assertz(node_set(Data, Node, Pairs)).

%!  tilde_node_counts(+Data, +Node, -Counts) is det.
%
%   Counts is the number of the node's examples per class.

tilde_node_counts(Data, Node, Counts) :-
    node_set(Data, Node, Pairs),
    class_counts(Data, Pairs, Counts).

class_counts(Data, Pairs, Counts) :-
    classes(Data, Cs), length(Cs, NC),
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(member(_-C, Pairs), inc(Acc, C)),
    Acc =.. [_|Counts].

inc(Acc, C) :- arg(C, Acc, V0), V1 is V0 + 1, nb_setarg(C, Acc, V1).

%!  tilde_score(+Data, +Node, +Path, +Candidates, -Counts) is det.
%
%   Path is the list of literals (user form, '$VAR'-numbered) of the
%   yes-path to Node; Candidates a list of literal lists.  Counts has one
%   list per candidate: the number of the node's examples per class for
%   which Path followed by the candidate succeeds.

tilde_score(Data, Node, Path, Cands, Counts) :-
    node_set(Data, Node, Pairs),
    classes(Data, Cs), length(Cs, NC),
    maplist(score_candidate(Data, Pairs, NC, Path), Cands, Counts).

score_candidate(Data, Pairs, NC, Path, Cand, Counts) :-
    append(Path, Cand, Lits0),
    varnumbers(k('$VAR'(0), Lits0), k(K, Lits)),
    stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        (   catch(count_covered(Data, Pairs, NC, Counts), error(_, _), fail)
        ->  true
        ;   count_covered_guarded(Data, Pairs, NC, Counts)
        ),
        erase(Ref)).

%   count_covered(+Data, +Pairs, +NClasses, -Counts)
%   The fast path: one error handler around the whole count.  A query
%   that raises an error on some example (e.g. comparing an atom with a
%   number) is recounted by count_covered_guarded/4, where such an
%   example is simply not covered.  Only error(_, _) is caught, never the
%   bridge's inference-limit exception.
count_covered(Data, Pairs, NC, Counts) :-
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(( member(Id-C, Pairs), \+ \+ Data:'$tilde_q'(Id) ), inc(Acc, C)),
    Acc =.. [_|Counts].

count_covered_guarded(Data, Pairs, NC, Counts) :-
    length(L, NC), maplist(=(0), L), Acc =.. [c|L],
    forall(( member(Id-C, Pairs), \+ \+ catch(Data:'$tilde_q'(Id), error(_, _), fail) ), inc(Acc, C)),
    Acc =.. [_|Counts].

%!  tilde_score_timed(+Data, +Node, +Path, +Candidates, -Counts, -Seconds) is det.
%
%   As tilde_score/5; Seconds is the wall-clock time the counting took
%   inside Prolog (so that a caller can tell evaluation from bridge cost).

tilde_score_timed(Data, Node, Path, Cands, Counts, Seconds) :-
    get_time(T0),
    tilde_score(Data, Node, Path, Cands, Counts),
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
    stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        partition(covers(Data), Pairs, YP, NP),
        erase(Ref)),
    retractall(node_set(Data, Yes, _)), assertz(node_set(Data, Yes, YP)),
    retractall(node_set(Data, No, _)), assertz(node_set(Data, No, NP)),
    class_counts(Data, YP, YC),
    class_counts(Data, NP, NC).

covers(Data, Id-_) :- \+ \+ catch(Data:'$tilde_q'(Id), error(_, _), fail).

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
    stored_conj(Data, K1, Lits1, Body),
    assertz(Data:('$tilde_r'(K1, C) :- Body, !), Ref).

classify_one(Data, Id, C) :-
    (   catch(Data:'$tilde_r'(Id, C0), error(_, _), fail) -> C = C0 ; C = 0 ).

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
    stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_a'(K, A1) :- Body), Ref),
        foldl(leaf_example(Data), Pairs, 0-0, Hits-Alts),
        erase(Ref)).

leaf_example(Data, Id-_, H0-A0, H-A) :-
    example(Data, Id, _, Demo),
    findall(X, catch(Data:'$tilde_a'(Id, X), error(_, _), fail), Xs0),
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
    stored_conj(Data, K, Lits, Body),
    setup_call_cleanup(
        assertz(Data:('$tilde_q'(K) :- Body), Ref),
        aggregate_all(count, ( member(Id, Ids), \+ \+ Data:'$tilde_q'(Id) ), Count),
        erase(Ref)).

%!  tilde_read_settings(+File, -Terms) is det.
%
%   Read an ACE settings file as data, as relnav_read:read_data_file/3
%   does (facts only, directives rejected with file and line), but with
%   ACE's mode operators `+-`, `-+` and `#` (prefix, local to this module)
%   so that `rmode(worn(+-X))` and `rmode(atom(+A, #[c, n]))` can be read.

tilde_read_settings(File, Terms) :-
    must_be(atom, File),
    (   exists_file(File)
    ->  true
    ;   throw(relnav_error(input, File, 0, "file does not exist", ""))
    ),
    setup_call_cleanup(open(File, read, S, [encoding(utf8)]),
                       read_settings_stream(S, File, Terms),
                       close(S)).

read_settings_stream(S, File, Terms) :-
    stream_property(S, position(P0)),
    stream_position_data(line_count, P0, Line0),
    catch(read_term(S, T0, [ variable_names(VNs), term_position(P),
                             syntax_errors(error), module(relnav_tilde) ]),
          error(syntax_error(What), Ctx),
          settings_syntax(File, Line0, What, Ctx)),
    (   T0 == end_of_file
    ->  Terms = []
    ;   stream_position_data(line_count, P, Line),
        copy_term(T0-VNs, T-VNs1),
        maplist([N=V]>>(V = '$VAR'(N)), VNs1),
        numbervars(T, 0, _, [singletons(false)]),
        relnav_read:check_clause(T, File, Line, [facts_only(true)]),
        format(string(Text), '~W', [T, [quoted(true), numbervars(true), spacing(next_argument), module(relnav_tilde)]]),
        Terms = [t(T, Line, Text)|Rest],
        read_settings_stream(S, File, Rest)
    ).

settings_syntax(File, Line0, What, Ctx) :-
    (   Ctx = stream(_, L, _, _), integer(L) -> Line = L
    ;   Line = Line0
    ),
    format(string(Msg), "syntax error: ~w", [What]),
    throw(relnav_error(syntax, File, Line, Msg, "")).

%!  tilde_drop(+Data) is det.
%
%   Forget data set Data: its examples, node sets and stored facts.

tilde_drop(Data) :-
    forall(( keyed(Data, N/A), A1 is A + 1, functor(H, N, A1) ),
           retractall(Data:H)),
    relnav_bridge:clear_module_facts(Data),
    retractall(example(Data, _, _, _)),
    retractall(node_set(Data, _, _)),
    retractall(keyed(Data, _)),
    retractall(classes(Data, _)),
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

%!  tilde_pred_info(+Data, -ExamplePreds, -BackgroundPreds) is det.
%
%   ExamplePreds: keyed predicates with facts of examples (Name/Arity, user
%   form); BackgroundPreds: predicates with background clauses
%   (Name/Arity as stored).

tilde_pred_info(Data, Ex, Bg) :-
    findall(N/A, ( keyed(Data, N/A), A1 is A + 1, functor(H, N, A1),
                   \+ \+ ( clause(Data:H, true), arg(1, H, K), integer(K) ) ), Ex0),
    sort(Ex0, Ex),
    findall(P, ( relnav_bridge:owned(Data, P), P = N/_, \+ sub_atom(N, 0, _, _, '$') ), Bg0),
    sort(Bg0, Bg).

%!  tilde_program_classify(+Module, +Head, +Examples, -Classes) is det.
%
%   Run an exported program loaded into Module: for every fact list of
%   Examples, the first answer C of Module:Head(Facts, C), or `none`.

tilde_program_classify(M, Head, Exs, Cs) :-
    maplist(program_class(M, Head), Exs, Cs).

program_class(M, Head, Fs, C) :-
    G =.. [Head, Fs, C0],
    (   catch(M:G, error(_, _), fail) -> C = C0 ; C = none ).

%!  tilde_clause_texts(+Clauses, -Texts) is det.
%
%   Write each clause of Clauses (variables as '$VAR'(Name), one scope per
%   clause) on one line, quoted and ending in a full stop, keeping the
%   variable names except that a variable occurring once is written `_`.

tilde_clause_texts(Clauses, Texts) :-
    maplist(named_clause_text, Clauses, Texts).

goal_text(Opts, G, S) :-
    format(string(S), "~W", [G, [priority(999)|Opts]]).

name_var(C, N=V) :-
    (   occurrences_of_var(V, C, 1) -> V = '$VAR'('_') ; V = '$VAR'(N) ).

named_clause_text(C0, Text) :-
    varnumbers_names(C0, C, Names),
    maplist(name_var(C), Names),
    Opts = [quoted(true), numbervars(true), spacing(next_argument)],
    (   C = (H :- B)
    ->  conj_list(B, Gs),
        maplist(goal_text(Opts), Gs, Ss),
        atomic_list_concat(Ss, ', ', BT),
        format(string(Text), "~W :- ~w.", [H, Opts, BT])
    ;   format(string(Text), "~W.", [C, Opts])
    ).

%!  tilde_example_facts(+Data, +Ids, -FactLists) is det.
%
%   FactLists has, for every example Id, the list of its facts as written
%   (user form, without the example number).

tilde_example_facts(Data, Ids, Lists) :-
    findall(N/A1, ( keyed(Data, N/A), A1 is A + 1 ), Ps),
    maplist(example_facts(Data, Ps), Ids, Lists).

example_facts(Data, Ps, Id, Facts) :-
    findall(F, ( member(N/A1, Ps), functor(S, N, A1), arg(1, S, Id),
                 clause(Data:S, true), S =.. [N, _|Args], F =.. [N|Args] ), Facts).
