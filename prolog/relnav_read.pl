:- module(relnav_read,
          [ read_data_file/3,           % +File, +Options, -Terms
            read_data_text/4,           % +Text, +Name, +Options, -Terms
            load_data_file/3,           % +File, +Module, +Options
            safe_body/3,                % +Body, +Allowed, -Offender
            data_error/4                % +File, +Line, +Format-Args, +Term
          ]).
/** <module> Reading user files as data, never as code

Every file a user hands to relnav (worlds, domains, ACE settings and
knowledge bases, traces, policies, T-R programs) is read here, term by term,
with read_term/3.  Nothing in the file is executed: directives (`:- G`, `?- G`)
are rejected, and so are clauses that would change how Prolog reads or runs
code (term_expansion/2, goal_expansion/2, ...).  Errors are thrown as

    relnav_error(Kind, File, Line, Message, TermText)

which the bridge turns into a Python InputError naming file and line.

Options (lists):

  - facts_only(Bool): reject clauses with a body (default true).
  - allowed(List): Name/Arity indicators a clause body may call besides
    safe built-ins and the safe library predicates data modules see
    (relnav_data_lib), decided by library(sandbox).
  - check_bodies(Bool): check rule bodies (default true); false only for a
    first pass that collects declarations.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(sandbox)).
:- use_module(library(varnumbers)).

%!  read_data_file(+File, +Options, -Terms) is det.
%
%   Terms is a list of t(Term, Line, Text) for the clauses of File, in order.
%   Variables of Term are bound to '$VAR'(Name); Text is the clause as written
%   by writeq/1 with those names.  Throws relnav_error/5 on syntax errors,
%   directives and forbidden clauses.

read_data_file(File, Options, Terms) :-
    must_be(atom, File),
    (   exists_file(File)
    ->  true
    ;   throw(relnav_error(input, File, 0, "file does not exist", ""))
    ),
    setup_call_cleanup(open(File, read, S, [encoding(utf8)]),
                       read_stream(S, File, Options, Terms),
                       close(S)).

%!  read_data_text(+Text, +Name, +Options, -Terms) is det.
%
%   As read_data_file/3, reading from the string Text; Name is used in errors.

read_data_text(Text, Name, Options, Terms) :-
    setup_call_cleanup(open_string(Text, S),
                       read_stream(S, Name, Options, Terms),
                       close(S)).

read_stream(S, File, Options, Terms) :-
    read_one(S, File, T0, Line, VNs),
    (   T0 == end_of_file
    ->  Terms = []
    ;   bind_var_names(T0, VNs, T),
        check_clause(T, File, Line, Options),
        format(string(Text), '~W', [T, [quoted(true), numbervars(true), spacing(next_argument)]]),
        Terms = [t(T, Line, Text)|Rest],
        read_stream(S, File, Options, Rest)
    ).

read_one(S, File, T, Line, VNs) :-
    stream_property(S, position(P0)),
    stream_position_data(line_count, P0, Line0),
    catch(read_term(S, T, [ variable_names(VNs), term_position(P),
                            syntax_errors(error), module(relnav_read)
                          ]),
          error(syntax_error(What), Ctx),
          syntax_failure(File, Line0, What, Ctx)),
    (   T == end_of_file
    ->  Line = Line0
    ;   stream_position_data(line_count, P, Line)
    ).

syntax_failure(File, Line0, What, Ctx) :-
    (   Ctx = stream(_, L, _, _), integer(L) -> Line = L
    ;   Ctx = file(_, L, _, _), integer(L) -> Line = L
    ;   Line = Line0
    ),
    format(string(Msg), "syntax error: ~w", [What]),
    throw(relnav_error(syntax, File, Line, Msg, "")).

bind_var_names(T0, VNs, T) :-
    copy_term(T0-VNs, T-VNs1),
    maplist([N=V]>>(V = '$VAR'(N)), VNs1),
    numbervars(T, 0, _, [singletons(false)]).

%!  check_clause(+Clause, +File, +Line, +Options) is det.
%
%   Throw unless Clause is acceptable data under Options.

check_clause(T, File, Line, _) :-
    var(T), !,
    data_error(File, Line, "a variable is not a clause"-[], T).
check_clause((:- D), File, Line, _) :- !,
    data_error(unsafe, File, Line, "directive rejected (files are data; nothing in them is run)"-[], (:- D)).
check_clause((?- D), File, Line, _) :- !,
    data_error(unsafe, File, Line, "directive rejected (files are data; nothing in them is run)"-[], (?- D)).
check_clause(T, File, Line, _) :-
    clause_head(T, H),
    forbidden_head(H), !,
    functor(H, N, A),
    data_error(unsafe, File, Line, "~w/~w changes how Prolog reads or runs code and is not allowed in a data file"-[N, A], T).
check_clause((H :- B), File, Line, Options) :- !,
    (   option(facts_only(true), Options, true)
    ->  data_error(unsafe, File, Line, "rules are not allowed here, only facts"-[], (H :- B))
    ;   (   callable(H) -> true
        ;   data_error(File, Line, "clause head is not callable"-[], (H :- B))
        ),
        option(allowed(Allowed), Options, []),
        (   option(check_bodies(false), Options)
        ->  true
        ;   safe_body(B, Allowed, Offender)
        ->  (   Offender == none
            ->  true
            ;   data_error(unsafe, File, Line, "clause body calls ~q, which is neither a declared predicate nor a safe built-in or library predicate"-[Offender], (H :- B))
            )
        ;   data_error(unsafe, File, Line, "clause body cannot be checked"-[], (H :- B))
        )
    ).
check_clause(T, File, Line, _) :-
    (   callable(T) -> true
    ;   data_error(File, Line, "not a fact"-[], T)
    ).

clause_head((H :- _), H) :- !.
clause_head((H --> _), H) :- !.
clause_head(H, H).

forbidden_head(H) :- var(H), !, fail.
forbidden_head(_:_).
forbidden_head(term_expansion(_, _)).
forbidden_head(term_expansion(_, _, _, _)).
forbidden_head(goal_expansion(_, _)).
forbidden_head(goal_expansion(_, _, _, _)).
forbidden_head((_ --> _)).
forbidden_head(H) :-
    callable(H),
    functor(H, N, A),
    functor(G, N, A),
    predicate_property(system:G, built_in).

%!  safe_body(+Body, +Allowed, -Offender) is semidet.
%
%   Offender is `none` if every goal of Body is a control construct, a call
%   of a predicate in Allowed (Name/Arity), or a built-in or library
%   predicate visible in data modules (relnav_data_lib) that
%   library(sandbox) accepts as safe; otherwise the first offending goal.

safe_body(B, _, Offender) :- var(B), !, Offender = B.
safe_body((A, B), Al, O) :- !, safe_pair(A, B, Al, O).
safe_body((A ; B), Al, O) :- !, safe_pair(A, B, Al, O).
safe_body((A -> B), Al, O) :- !, safe_pair(A, B, Al, O).
safe_body((A *-> B), Al, O) :- !, safe_pair(A, B, Al, O).
safe_body(\+ A, Al, O) :- !, safe_body(A, Al, O).
safe_body(findall(_, G, _), Al, O) :- !, safe_body(G, Al, O).
safe_body(forall(A, B), Al, O) :- !, safe_pair(A, B, Al, O).
safe_body(aggregate_all(_, G, _), Al, O) :- !, safe_body(G, Al, O).
safe_body(G, Al, none) :-
    callable(G),
    functor(G, N, A),
    memberchk(N/A, Al), !.
safe_body(!, _, none) :- !.
safe_body(true, _, none) :- !.
safe_body(G, _, O) :-
    callable(G),
    functor(G, N, A),
    functor(Fresh, N, A),
    (   visible_safe(Fresh)
    ->  O = none
    ;   O = G
    ).

% A built-in, or a library predicate that data modules import through
% relnav_data_lib (sum_list/2, nth1/3, pairs_keys_values/3, ...), that is not a
% meta-predicate and that library(sandbox) accepts.
visible_safe(G) :-
    (   predicate_property(system:G, built_in)
    ->  M = system
    ;   predicate_property(relnav_data_lib:G, imported_from(_))
    ->  M = relnav_data_lib
    ),
    \+ predicate_property(M:G, meta_predicate(_)),
    catch(safe_goal(M:G), _, fail).

safe_pair(A, B, Al, O) :-
    safe_body(A, Al, OA),
    (   OA == none
    ->  safe_body(B, Al, O)
    ;   O = OA
    ).

%!  data_error(+File, +Line, +Format-Args, +Term) is det.
%!  data_error(+Kind, +File, +Line, +Format-Args, +Term) is det.
%
%   Throw relnav_error(Kind, File, Line, Message, TermText); Kind is `input`
%   (malformed data, the default) or `unsafe` (a term that could run code).

data_error(File, Line, Fmt-Args, Term) :-
    data_error(input, File, Line, Fmt-Args, Term).

data_error(Kind, File, Line, Fmt-Args, Term) :-
    format(string(Msg), Fmt, Args),
    (   var(Term) -> TermText = "_"
    ;   format(string(TermText), '~W', [Term, [quoted(true), numbervars(true), max_depth(12)]])
    ),
    throw(relnav_error(Kind, File, Line, Msg, TermText)).

%!  load_data_file(+File, +Module, +Options) is det.
%
%   Read File with read_data_file/3 and add its clauses to Module (created as
%   a data module seeing only `system`).  Either every clause is added or,
%   on an error, none is (the module is left as it was).  Extra option:
%   vocabulary(List) of Name/Arity the file may define (default: any).

load_data_file(File, Module, Options) :-
    read_data_file(File, Options, Terms),
    option(vocabulary(Vocab), Options, any),
    maplist(check_vocab(File, Vocab), Terms),
    maplist(unbind_clause, Terms, Clauses),
    relnav_bridge:data_module(Module),
    forall(member(C, Clauses), relnav_bridge:add_module_facts(Module, [C])).

check_vocab(_, any, _) :- !.
check_vocab(File, Vocab, t(T, Line, _)) :-
    clause_head(T, H),
    functor(H, N, A),
    (   memberchk(N/A, Vocab)
    ->  true
    ;   data_error(File, Line, "~w/~w is not in the vocabulary of this file"-[N, A], T)
    ).

unbind_clause(t(T, _, _), C) :-
    varnumbers_names(T, C0, _),
    varnumbers(C0, 0, C).
