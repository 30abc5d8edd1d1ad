:- module(relnav_bridge,
          [ bridge_text/2,              % +CallText, -Json
            bridge_solve/6,             % +Module, +GoalText, +Bindings, +Max, +Limit, -Json
            bridge_count/5,             % +Module, +GoalText, +Bindings, +Limit, -Json
            bridge_apply/5,             % +Module, +Name, +Args, +Limit, -Json
            term_json/2,                % +Term, -JsonDict
            data_module/1,              % +Module
            set_module_facts/2,         % +Module, +Facts
            add_module_facts/2,         % +Module, +Facts
            own_predicate/2,            % +Module, +Name/Arity
            clear_module_facts/1        % +Module
          ]).
/** <module> The Python side's single entry point into SWI-Prolog

Python (bridge/engine.py) calls only the predicates of this module.  A goal
arrives as text plus a list of `bind(Name, Value)` bindings written by the one quoting
function of relnav (relnav/prolog_text.py); the goal is parsed here with its
variable names, the bindings are unified by name, and every answer comes back
as one JSON text: `{"ok": [Answer, ...]}` or `{"error": {...}}`.  Every call
runs under `call_with_inference_limit/3`; exceeding it is reported as an error
of kind `resource`, never as a silent failure.

Terms are encoded as JSON as follows: atoms as strings, numbers as numbers,
proper lists as arrays, strings as `{"s": Text}`, variables as `{"v": Name}`,
other compounds as `{"f": Name, "a": [Args]}`; the atoms true, false and
null, which JSON would read as constants, as `{"a": Atom}`.
*/

:- use_module(library(http/json)).
:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

%!  bridge_text(+CallText:string, -Json:string) is det.
%
%   CallText is the text of a bridge_solve/6 or bridge_count/5 call without
%   its last argument; run it and unify Json with its answer.  This is the
%   predicate the Python engine calls through the C interface, so that no
%   answer crosses pyswip's term conversion.

bridge_text(CallText, Json) :-
    catch(term_string(Call, CallText), E, true),
    (   nonvar(E)
    ->  error_json(E, Json)
    ;   Call =.. [F|Args], memberchk(F, [bridge_solve, bridge_count])
    ->  append(Args, [Json], Args1),
        Goal =.. [F|Args1],
        call(Goal)
    ;   error_json(domain_error(bridge_call, Call), Json)
    ).

error_json(E, Json) :-
    error_result(E, R),
    with_output_to(string(Json), json_write_dict(current_output, R, [width(0)])).

%!  bridge_solve(+Module, +GoalText, +Bindings, +Max, +Limit, -Json) is det.
%
%   Parse GoalText, bind the variables named in Bindings (`bind(Name, Value)`),
%   collect at most Max answers (Max = inf for all) of Module:Goal under an
%   inference limit of Limit, and unify Json with the encoded result text.

bridge_solve(Module, GoalText, Bindings, Max, Limit, Json) :-
    guarded(Json, Module, GoalText, Bindings, Limit, solve(Max)).

%!  bridge_count(+Module, +GoalText, +Bindings, +Limit, -Json) is det.
%
%   As bridge_solve/6 but answers the number of solutions.

bridge_count(Module, GoalText, Bindings, Limit, Json) :-
    guarded(Json, Module, GoalText, Bindings, Limit, count).

%!  bridge_apply(+Module, +Name, +Args:list, +Limit, -Json) is det.
%
%   Call Module:Name(Arg1, ..., ArgN, Out) once under an inference limit of
%   Limit and unify Json with the encoded `{"ok": Out}` (or the error).
%   There is no goal text to parse: the Python engine builds Args (atoms,
%   strings, numbers, lists; compounds from their text) through the C
%   interface.  This is the path for calls made thousands of times per run
%   (a policy decision, an interpreter tick); a failing call is an error.

bridge_apply(Module, Name, Args, Limit, Json) :-
    catch(apply_(Module, Name, Args, Limit, Out),
          Error,
          ( error_result(Error, Result), Out = '$error'(Result) )),
    answer_json(Out, Json).

apply_(Module, Name, Args, Limit, Out) :-
    must_be(atom, Module),
    must_be(atom, Name),
    must_be(list, Args),
    append(Args, [Out], CallArgs),
    Goal =.. [Name|CallArgs],
    call_with_inference_limit(once(Module:Goal), Limit, Status),
    !,
    (   Status == inference_limit_exceeded
    ->  length(Args, N),
        throw(relnav_limit(Limit, Module:Name/N))
    ;   true
    ).
apply_(Module, Name, Args, _, _) :-
    length(Args, N),
    throw(relnav_failed(Module:Name/N)).

answer_json(Out, Json) :-
    (   nonvar(Out), Out = '$error'(R)
    ->  with_output_to(string(Json),
                       json_write_dict(current_output, R, [width(0)]))
    ;   ok_json(Out, Json)
    ).

guarded(Json, Module, GoalText, Bindings, Limit, Runner) :-
    catch(guarded_(Module, GoalText, Bindings, Limit, Runner, Out),
          Error,
          ( error_result(Error, Result), Out = '$error'(Result) )),
    answer_json(Out, Json).

guarded_(Module, GoalText, Bindings, Limit, Runner, Out) :-
    must_be(atom, Module),
    term_string(Goal, GoalText, [variable_names(VarNames), module(Module)]),
    bind_names(Bindings, VarNames),
    free_names(VarNames, Names),
    call_with_inference_limit(run(Runner, Module, Goal, Names, Out), Limit, Status),
    (   Status == inference_limit_exceeded
    ->  throw(relnav_limit(Limit, GoalText))
    ;   true
    ).

bind_names([], _).
bind_names([bind(Name, Value)|T], VarNames) :-
    (   memberchk(Name=Var, VarNames)
    ->  Var = Value
    ;   domain_error(bound_variable_of_goal, Name)
    ),
    bind_names(T, VarNames).

free_names([], []).
free_names([N=V|T], Names) :-
    (   var(V), \+ sub_atom(N, 0, _, _, '_')
    ->  Names = [N-V|Rest]
    ;   Names = Rest
    ),
    free_names(T, Rest).

run(solve(Max), Module, Goal, Names, Answers) :-
    collect(Module, Goal, Names, Max, Answers).
run(count, Module, Goal, _, N) :-
    aggregate_all(count, Module:Goal, N).

collect(Module, Goal, Names, Max, Answers) :-
    pairs_keys_values(Names, Keys, Vars),
    Template =.. [v|Vars],
    (   Max == inf
    ->  findall(Template, Module:Goal, Rows)
    ;   findnsols(Max, Template, Module:Goal, Rows), !
    ;   Rows = []
    ),
    maplist(row_dict(Keys), Rows, Answers).

row_dict(Keys, Row, Answer) :-
    Row =.. [v|Values],
    copy_term(Values, Copy),
    numbervars(Copy, 0, _, [singletons(false)]),
    pairs_keys_values(Pairs, Keys, Copy),
    Answer = answer(Pairs).

%!  term_json(+Term, -Json) is det.
%
%   Json is the JSON dict/list/number/string encoding of Term (see module
%   documentation).  `answer(Pairs)` rows become JSON objects.

term_json(V, _{v: Name}) :- var(V), !, format(atom(Name), '~p', [V]).
term_json('$VAR'(N), _{v: Name}) :- !,
    (   atom(N) -> Name = N ; format(atom(Name), '_G~w', [N]) ).
term_json(answer(Pairs), Dict) :- !,
    maplist(pair_json, Pairs, JPairs),
    dict_pairs(Dict, _, JPairs).
term_json([], []) :- !.
term_json(X, X) :- number(X), !.
term_json(X, _{a: S}) :- json_constant(X), !, atom_string(X, S).
term_json(X, X) :- atom(X), !.
term_json(X, _{s: X}) :- string(X), !.
term_json(L, J) :- is_list(L), !, maplist(term_json, L, J).
term_json(T, _{f: Name, a: JArgs}) :-
    compound_name_arguments(T, Name, Args),
    maplist(term_json, Args, JArgs).

pair_json(K-V, K-J) :- term_json(V, J).

%   ok_json(+Out, -Json) is det.
%
%   Json is the text `{"ok": Encoded}` with Encoded the term_json/2 encoding
%   of Out, written directly as text pieces: every bridge answer goes
%   through here, and this is several times faster than building dicts for
%   library(http/json).

ok_json(Out, Json) :-
    jt(Out, Pieces, ['}']),
    atomics_to_string(['{"ok":'|Pieces], Json).

jt(V, ['{"v":'|T0], T) :- var(V), !,
    format(atom(N), '~p', [V]), jstr(N, T0, ['}'|T]).
jt('$VAR'(N), ['{"v":'|T0], T) :- !,
    (   atom(N) -> Name = N ; format(atom(Name), '_G~w', [N]) ),
    jstr(Name, T0, ['}'|T]).
jt(answer(Pairs), ['{'|T0], T) :- !, jpairs(Pairs, T0, T).
jt([], ['[]'|T], T) :- !.
jt(X, [S|T], T) :- number(X), !, jnum(X, S).
jt(X, ['{"a":'|T0], T) :- json_constant(X), !, jstr(X, T0, ['}'|T]).
jt(X, T0, T) :- atom(X), !, jstr(X, T0, T).
jt(X, ['{"s":'|T0], T) :- string(X), !, jstr(X, T0, ['}'|T]).
jt(L, ['['|T0], T) :- is_list(L), !, jlist(L, T0, [']'|T]).
jt(C, ['{"f":'|T0], T) :-
    compound_name_arguments(C, Name, Args),
    jstr(Name, T0, [',"a":['|T1]),
    jlist(Args, T1, [']}'|T]).

jlist([], T, T).
jlist([X|Xs], T0, T) :- jt(X, T0, T1), jlist_rest(Xs, T1, T).
jlist_rest([], T, T).
jlist_rest([X|Xs], [','|T0], T) :- jt(X, T0, T1), jlist_rest(Xs, T1, T).

jpairs([], ['}'|T], T).
jpairs([K-V|Ps], T0, T) :- jstr(K, T0, [':'|T1]), jt(V, T1, T2), jpairs_rest(Ps, T2, T).
jpairs_rest([], ['}'|T], T).
jpairs_rest([K-V|Ps], [','|T0], T) :- jstr(K, T0, [':'|T1]), jt(V, T1, T2), jpairs_rest(Ps, T2, T).

jnum(X, S) :-
    (   integer(X) -> S = X
    ;   X =:= inf -> S = 'Infinity'
    ;   X =:= -inf -> S = '-Infinity'
    ;   X =\= X -> S = 'NaN'
    ;   S = X
    ).

% A JSON string: plain text is quoted as is, anything else by library(http/json).
jstr(A, ['"', A, '"'|T], T) :- plain_text(A), !.
jstr(A, [S|T], T) :-
    atom_string(A, Str),
    with_output_to(string(S), json_write(current_output, Str)).

% Plain: no quote, backslash or control character.  split_string/4 finds
% them in C (twice as fast as a loop over the codes); it cannot take NUL
% as a separator, hence the second test.
plain_text(A) :-
    json_special(Special),
    split_string(A, Special, "", [_]),
    \+ sub_atom(A, _, _, _, '\0\').

:- dynamic json_special/1.
:- numlist(1, 31, Controls),
   string_codes(Special, [0'", 0'\\|Controls]),
   retractall(json_special(_)),
   assertz(json_special(Special)).

json_constant(true).
json_constant(false).
json_constant(null).

error_result(relnav_limit(Limit, Goal), _{error: _{kind: resource, message: Msg}}) :- !,
    format(string(Msg), "inference limit of ~D exceeded while answering: ~w", [Limit, Goal]).
error_result(relnav_failed(Goal), _{error: _{kind: prolog, message: Msg, term: TermText}}) :- !,
    format(string(Msg), "goal failed: ~q (with an output argument added)", [Goal]),
    format(string(TermText), '~q', [Goal]).
error_result(relnav_error(Kind, File, Line, Message, TermText),
             _{error: _{kind: Kind, file: File, line: Line, message: Message, term: TermText}}) :- !.
error_result(Error, _{error: _{kind: prolog, message: Msg, term: TermText}}) :-
    message_string(Error, Msg),
    format(string(TermText), '~q', [Error]).

message_string(Error, Msg) :-
    (   catch(message_to_codes(Error, Msg0), _, fail)
    ->  Msg = Msg0
    ;   format(string(Msg), '~q', [Error])
    ).

message_to_codes(Error, Msg) :-
    '$messages':translate_message(Error, Lines, []),
    with_output_to(string(Msg0), print_message_lines(current_output, '', Lines)),
    split_string(Msg0, "", "\n ", [Msg]).

%!  data_module(+Module) is det.
%
%   Make Module a data module that sees only the system module and the
%   library exports of relnav_data_lib: facts and clauses added to it cannot
%   leak into, or be shadowed by, any other module.  Calls of undefined
%   predicates fail.

data_module(Module) :-
    must_be(atom, Module),
    set_module(Module:base(system)),
    add_import_module(Module, relnav_data_lib, end),
    set_prolog_flag(Module:unknown, fail).

:- dynamic owned/2.                 % owned(Module, Name/Arity): added by the bridge

%!  set_module_facts(+Module, +Facts) is det.
%
%   Remove every fact the bridge added to Module, then add Facts.

set_module_facts(Module, Facts) :-
    clear_module_facts(Module),
    add_module_facts(Module, Facts).

%!  add_module_facts(+Module, +Facts) is det.
%
%   assertz/1 every fact (or clause) of the list Facts into Module.

add_module_facts(Module, Facts) :-
    must_be(list, Facts),
    maplist(add_fact(Module), Facts).

add_fact(Module, Fact) :-
    must_be(callable, Fact),
    (   Fact = (Head :- _) -> true ; Head = Fact ),
    functor(Head, N, A),
    own_predicate(Module, N/A),
    assertz(Module:Fact).

%!  own_predicate(+Module, +PI) is det.
%
%   Declare Module:PI dynamic and record it as the bridge's, so that
%   clear_module_facts/1 empties it.  Callers that assert many facts of a
%   few predicates declare each predicate once and then assertz/1 directly.

own_predicate(Module, N/A) :-
    (   owned(Module, N/A)
    ->  true
    ;   dynamic(Module:N/A),
        assertz(owned(Module, N/A))
    ).

%!  clear_module_facts(+Module) is det.
%
%   Retract all clauses of the predicates the bridge created in Module.

clear_module_facts(Module) :-
    forall(owned(Module, N/A),
           ( functor(H, N, A), retractall(Module:H) )).
