:- module(relnav_clause_text,
          [ tilde_clause_text/2,        % +Clause, -Text
            tilde_clause_texts/2,       % +Clauses, -Texts
            tilde_thread_clauses/3,     % +Data, +Ex, -Texts
            tilde_load_program/2        % +File, +Module
          ]).
/** <module> The programs the tree learner saves: their clause text, and loading them back

Clauses are written on one line, quoted, ending in a full stop, with
spacing `p(A, b)`, for the saved programs of relnav's tree learner
(relnav/tilde/export.py).  A saved program is loaded back as data.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(varnumbers)).
:- use_module(relnav_tilde_data, [tilde_bg_clauses/2]).
:- use_module(relnav_read, [read_data_file/3, spec_pi/2]).
:- use_module(relnav_bridge, [data_module/1, own_predicate/2, add_module_facts/2]).

%!  tilde_thread_clauses(+Data, +Ex, -Texts) is det.
%
%   Texts are the background clauses of Data as clause text for an
%   exported program, with the example number replaced by the variable
%   named Ex: a background clause of a keyed predicate takes the example
%   (named Ex) as first argument; other clauses are written as they are.

tilde_thread_clauses(Data, Ex, Texts) :-
    tilde_bg_clauses(Data, Clauses),
    findall(Text,
            ( member(c(H, B, Keyed), Clauses),
              (   Keyed == true -> ExName = Ex ; ExName = '' ),
              clause_text_ex((H :- B), ExName, Text)
            ),
            Texts).

%!  tilde_clause_text(+Clause, -Text) is det.
%
%   Text is Clause (variables as '$VAR'(Name)) written on one line, quoted,
%   ending in a full stop; variables renamed A, B, ... and `_` for
%   singletons.

tilde_clause_text(Clause0, Text) :-
    varnumbers_names(Clause0, Clause, _),
    clause_text_ex(Clause, '', Text).

clause_text_ex(Clause, Ex, Text) :-
    copy_term(Clause, C),
    (   Ex \== '', C = (H :- _), compound(H), arg(1, H, V), var(V)
    ->  occurrences_of_var(V, C, NV),
        (   NV > 1 -> V = '$VAR'(Ex) ; V = '$VAR'('_') )
    ;   true
    ),
    numbervars(C, 0, _, [singletons(true)]),
    Opts = [quoted(true), numbervars(true), spacing(next_argument)],
    (   C = (H1 :- true)
    ->  format(string(Text), "~W.", [H1, Opts])
    ;   C = (H1 :- B1)
    ->  body_text(B1, Opts, BT),
        format(string(Text), "~W :- ~w.", [H1, Opts, BT])
    ;   format(string(Text), "~W.", [C, Opts])
    ).

body_text(B, Opts, BT) :-
    conj_list(B, Gs),
    maplist(goal_text(Opts), Gs, Ss),
    atomic_list_concat(Ss, ', ', BT).

goal_text(Opts, G, S) :-
    format(string(S), "~W", [G, [priority(999)|Opts]]).

conj_list((A, B), L) :- !, conj_list(A, LA), conj_list(B, LB), append(LA, LB, L).
conj_list(G, [G]).

%!  tilde_clause_texts(+Clauses, -Texts) is det.
%
%   Write each clause of Clauses (variables as '$VAR'(Name), one scope per
%   clause) on one line, quoted and ending in a full stop, keeping the
%   variable names except that a variable occurring once is written `_`.

tilde_clause_texts(Clauses, Texts) :-
    maplist(named_clause_text, Clauses, Texts).

name_var(C, N=V) :-
    (   occurrences_of_var(V, C, 1) -> V = '$VAR'('_') ; V = '$VAR'(N) ).

named_clause_text(C0, Text) :-
    varnumbers_names(C0, C, Names),
    maplist(name_var(C), Names),
    Opts = [quoted(true), numbervars(true), spacing(next_argument)],
    (   C = (H :- B)
    ->  body_text(B, Opts, BT),
        format(string(Text), "~W :- ~w.", [H, Opts, BT])
    ;   format(string(Text), "~W.", [C, Opts])
    ).

%!  tilde_load_program(+File, +Module) is det.
%
%   Load a program saved by the tree learner into the data module Module,
%   reading it as data (relnav_read, declarations(true)): its `:- dynamic
%   Name/Arity` declarations (the example predicates of the key layout,
%   whose facts come from the user, and the background's predicates
%   declared without clauses) declare those predicates in Module; its other
%   declarations (discontiguous) change nothing; nothing is run; rule
%   bodies may call the file's own and declared predicates and safe
%   built-ins.  All or nothing: an error leaves Module as it was.

tilde_load_program(File, Module) :-
    Opts0 = [facts_only(false), declarations(true)],
    read_data_file(File, [check_bodies(false)|Opts0], Terms0),
    findall(PI, ( member(t(T, _, _), Terms0), program_pi(T, PI) ), PIs0),
    sort(PIs0, PIs),
    read_data_file(File, [allowed(PIs)|Opts0], Terms),
    findall(C, ( member(t(T, _, _), Terms), T \= (:- _),
                 varnumbers_names(T, C0, _), varnumbers(C0, 0, C) ), Clauses),
    data_module(Module),
    forall(( member(t((:- dynamic(Spec)), _, _), Terms), spec_pi(Spec, PI) ),
           own_predicate(Module, PI)),
    forall(member(C, Clauses), add_module_facts(Module, [C])).

program_pi((:- dynamic(Spec)), PI) :- !, spec_pi(Spec, PI).
program_pi((:- _), _) :- !, fail.
program_pi((H :- _), N/A) :- !, functor(H, N, A).
program_pi(H, N/A) :- functor(H, N, A).
