:- module(relnav_bridge,
          [ bridge_text/2,              % +CallText, -Json
            bridge_solve/6,             % +Module, +GoalText, +Bindings, +Max, +Limits, -Json
            bridge_count/5,             % +Module, +GoalText, +Bindings, +Limits, -Json
            bridge_apply/5,             % +Module, +Name, +Args, +Limits, -Json
            max_term_depth/1,           % -Depth
            note_data_file/2,           % +Module, +File
            take_aborted/1,             % -Json
            user_call/1,                % :Goal
            user_holds/1,               % :Goal
            user_exception/2,           % +Exception, :Goal
            user_error_fails/2,         % +Exception, :Goal
            data_module/1,              % +Module
            set_module_facts/2,         % +Module, +Facts
            add_module_facts/2,         % +Module, +Facts
            own_predicate/2,            % +Module, +Name/Arity
            clear_module_facts/1,       % +Module
            forget_module/1             % +Module
          ]).
/** <module> The Python side's single entry point into SWI-Prolog

Python (bridge/engine.py) calls only the predicates of this module.  A goal
arrives as text plus a list of `bind(Name, Value)` bindings written by the one quoting
function of relnav (relnav/prolog_text.py); the goal is parsed here with its
variable names, the bindings are unified by name, and every answer comes back
as one JSON text: `{"ok": [Answer, ...]}` or `{"error": {...}}`.

Every call is *bounded* and *contained* (bounded_call/3):

  - it runs under `call_with_inference_limit/3` and under a wall-clock
    limit (sleeping costs no inferences: see time_up/1), both given by the
    caller as `limits(Inferences, Seconds)`; exceeding either is an error of
    kind `resource` naming the limit, never a silent failure (user code that
    throws `inference_limit_exceeded` itself, which call_with_inference_limit/3
    answers as it answers the limit, is told apart by the inferences it used:
    see inference_limit_reached/0);
  - Prolog's random number generator starts each call from one fixed state
    (reset_random/0);
  - nothing it prints reaches the process's output: current output is
    captured and dropped, `user_output` and `user_error` point to a null
    stream, and print_message/2 is silenced (user:message_hook/3) for the
    duration of the call;
  - an exception raised by the code of a *data module* (the clauses of a
    user's policy, background or domain file, called through user_call/1)
    is recorded where it is raised and reported as an error of kind `user`
    naming the user's file and predicate, so that a data file that throws
    `relnav_error(...)` is never taken for relnav's own error; abort/0 and
    halt/0,1 in user code are reported the same way, and halt cannot end
    the process during a call (it is cancelled).

Terms are encoded as JSON as follows: atoms as strings, numbers as numbers,
proper lists as arrays, strings as `{"s": Text}`, variables as `{"v": Name}`,
other compounds as `{"f": Name, "a": [Args]}`; the atoms true, false and
null, which JSON would read as constants, as `{"a": Atom}`.  A subterm
nested deeper than the JSON nesting Python decodes recursively (see
json_depth/1) is sent flat, as `{"p": [Node, ...]}`: the nodes in prefix
order, each compound as `{"c": Name, "n": Arity}` followed by its
arguments, each list as `{"l": Length}` followed by its elements, other
nodes as above.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

% Exceptions are handled by the bridge (and reported to Python), never by
% the debugger.
:- set_prolog_flag(debug_on_error, false).

%!  max_term_depth(-Depth:integer) is det.
%
%   The nesting depth of terms relnav accepts from a data file and that
%   every walk over terms, in Prolog and in Python, must handle (proper
%   lists count as one level, whatever their length).  The same constant
%   is relnav.prolog_text.MAX_TERM_DEPTH.

max_term_depth(5000).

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
    error_result(E, [], R),
    dict_json(R, Json).

%!  bridge_solve(+Module, +GoalText, +Bindings, +Max, +Limits, -Json) is det.
%
%   Parse GoalText, bind the variables named in Bindings (`bind(Name, Value)`),
%   collect at most Max answers (Max = inf for all) of Module:Goal under
%   Limits (`limits(Inferences, Seconds)`, see bounded_call/3), and unify
%   Json with the encoded result text.

bridge_solve(Module, GoalText, Bindings, Max, Limits, Json) :-
    guarded(Json, Module, GoalText, Bindings, Limits, solve(Max)).

%!  bridge_count(+Module, +GoalText, +Bindings, +Limits, -Json) is det.
%
%   As bridge_solve/6 but answers the number of solutions.

bridge_count(Module, GoalText, Bindings, Limits, Json) :-
    guarded(Json, Module, GoalText, Bindings, Limits, count).

%!  bridge_apply(+Module, +Name, +Args:list, +Limits, -Json) is det.
%
%   Call Module:Name(Arg1, ..., ArgN, Out) once under Limits (see
%   bounded_call/3) and unify Json with the encoded `{"ok": Out}` (or the
%   error).  There is no goal text to parse: the Python engine builds Args
%   (atoms, strings, numbers, lists; compounds from their text) through the
%   C interface.  This is the path for calls made thousands of times per run
%   (a policy decision, an interpreter tick); a failing call is an error.

bridge_apply(Module, Name, Args, Limits, Json) :-
    catch(apply_(Module, Name, Args, Limits, Out),
          Error,
          recover(Error, [Module|Args], Out)),
    answer_json(Out, Json).

%   recover(+Error, +Context, -Out): Out is the error result of Error.  An
%   abort cannot be stopped by catch/3 (SWI-Prolog throws '$aborted' again
%   after the recovery goal), so its result is kept for take_aborted/1,
%   which the engine calls when a query ends in an abort.
recover(Error, Context, '$error'(Result)) :-
    error_result(Error, Context, Result),
    (   aborted(Error)
    ->  dict_json(Result, Json),
        nb_setval(relnav_aborted, Json)
    ;   true
    ).

%!  take_aborted(-Json:string) is det.
%
%   The error answer of the last call that ended in abort/0 (see recover/3),
%   then forgotten.

take_aborted(Json) :-
    (   nb_current(relnav_aborted, J), J \== none
    ->  Json = J
    ;   Json = "{\"error\": {\"kind\": \"prolog\", \"message\": \"the call was aborted\"}}"
    ),
    nb_setval(relnav_aborted, none).

apply_(Module, Name, Args, Limits, Out) :-
    must_be(atom, Module),
    must_be(atom, Name),
    must_be(list, Args),
    append(Args, [Out], CallArgs),
    Goal =.. [Name|CallArgs],
    length(Args, N),
    (   is_data_module(Module)                  % the user's predicate itself: contained
    ->  Call = user_call(Module:Goal)
    ;   Call = Module:Goal
    ),
    (   bounded_call(once(Call), Limits, Module:Name/N)
    ->  true
    ;   throw(relnav_failed(Module:Name/N))
    ).

answer_json(Out, Json) :-
    (   nonvar(Out), Out = '$error'(R)
    ->  dict_json(R, Json)
    ;   catch(ok_json(Out, Json), E, true),
        (   var(E)
        ->  true
        ;   error_result(relnav_unencodable(E), [], R),
            dict_json(R, Json)
        )
    ).

guarded(Json, Module, GoalText, Bindings, Limits, Runner) :-
    catch(guarded_(Module, GoalText, Bindings, Limits, Runner, Out),
          Error,
          recover(Error, [Module|Bindings], Out)),
    answer_json(Out, Json).

guarded_(Module, GoalText, Bindings, Limits, Runner, Out) :-
    must_be(atom, Module),
    term_string(Goal, GoalText, [variable_names(VarNames), module(Module)]),
    bind_names(Bindings, VarNames),
    free_names(VarNames, Names),
    bounded_call(run(Runner, Module, Goal, Names, Out), Limits, GoalText).

%!  bounded_call(:Goal, +Limits, +What) is semidet.
%
%   Call Goal once, bounded and contained (see the module documentation).
%   Limits is `limits(Inferences, Seconds)` (Seconds `inf` or 0 for no
%   wall-clock limit) or an integer (an inference limit alone); What names
%   the call in the limit errors: `relnav_limit(Inferences, What)` and
%   `relnav_time_limit(Seconds, What)`.

bounded_call(Goal, Limits, What) :-
    (   Limits = limits(Inf, Secs) -> true ; Inf = Limits, Secs = inf ),
    must_be(nonneg, Inf),
    flag(relnav_bridge_call, Id0, Id0 + 1),
    Id is Id0 + 1,
    setup_call_cleanup(
        enter_call(Id, Secs, What, Saved),
        with_output_to(string(_), limited(Goal, Inf, What, Status)),
        leave_call(Saved)),
    (   nb_current(relnav_halted, Halt), Halt \== none
    ->  nb_setval(relnav_halted, none),
        throw(Halt)
    ;   true
    ),
    Status \== fail.

limited(Goal, Inf, What, Status) :-
    statistics(inferences, I0),
    nb_setval(relnav_inferences, budget(I0, Inf)),
    (   call_with_inference_limit(Goal, Inf, Status0)
    ->  (   Status0 \== inference_limit_exceeded
        ->  Status = Status0
        ;   inference_limit_reached
        ->  throw(relnav_limit(Inf, What))
        ;   throw(inference_limit_exceeded)     % thrown by code, not the limit: error_result/3 tells whose
        )
    ;   Status = fail
    ).

%   inference_limit_reached: the current call has used up its inference
%   limit.  call_with_inference_limit/3 answers inference_limit_exceeded
%   both when the engine stops the goal at the limit and when the goal
%   throws that atom itself; the engine does so only once the count of
%   inferences since the call began passes the limit, so a throw before that
%   is the user code's own exception (a throw within a few inferences of the
%   limit counts as the limit: the engine would have stopped the goal there).
%   Outside a bridge call (a caller's own call_with_inference_limit/3) the
%   exception is taken for that limit.
inference_limit_reached :-
    (   nb_current(relnav_call, Id), Id \== none,
        nb_current(relnav_inferences, budget(I0, Inf))
    ->  statistics(inferences, I),
        I - I0 >= Inf
    ;   true
    ).

enter_call(Id, Secs, What, Saved) :-
    reset_inference_limit,
    reset_random,
    nb_setval(relnav_halted, none),
    nb_setval(relnav_reading, none),
    nb_setval(relnav_user_raise, none),
    nb_setval(relnav_wrapped, none),
    nb_setval(relnav_call, Id),
    (   timed(Secs)
    ->  get_time(Now),
        Deadline is Now + Secs,
        nb_setval(relnav_deadline, d(Deadline, Secs, What, Id))
    ;   true
    ),
    std_streams(Out, Err, Null),
    set_stream(Null, alias(user_output)),
    set_stream(Null, alias(user_error)),
    Saved = streams(Out, Err).

leave_call(streams(Out, Err)) :-
    set_stream(Out, alias(user_output)),
    set_stream(Err, alias(user_error)),
    nb_setval(relnav_deadline, none),
    nb_setval(relnav_call, none).

timed(Secs) :- number(Secs), Secs > 0, Secs =\= inf.

%   reset_inference_limit: no inference limit is in force.  Bridge calls are
%   never nested, so one left in force at the start of a call is stale: the
%   limit of an earlier call whose restoring was cut short by an exception
%   (say the wall-clock limit's, raised from a signal handler at the wrong
%   moment).  It would throw a bare inference_limit_exceeded in this call,
%   outside the inner call_with_inference_limit/3 that reports it.
reset_inference_limit :-
    \+ system:'$inference_limit_false'(9223372036854775807).

%   reset_random: Prolog's random number generator starts every call from
%   one fixed state.  relnav's seed does not reach that generator, so the
%   safe reader refuses the draws it can see (relnav_read's random_goal/1);
%   an expression built at run time (a fact's random(10) evaluated by
%   is/2) it cannot see, and this makes such a call give the same answer
%   every time.  (Restoring a state is cheap; seeding is not, hence the
%   state is kept.)
:- dynamic random_start/1.
reset_random :-
    (   random_start(S)
    ->  (   S == none -> true ; set_random(state(S)) )
    ;   catch(( set_random(seed(0)), random_property(state(S)) ), _, fail)
    ->  assertz(random_start(S))
    ;   assertz(random_start(none))
    ).

%   std_streams(-Out, -Err, -Null): the streams of user_output and
%   user_error outside calls (looked up once) and a null stream.
:- dynamic std_streams_/3.
std_streams(Out, Err, Null) :-
    (   std_streams_(Out0, Err0, Null0)
    ->  Out = Out0, Err = Err0, Null = Null0
    ;   stream_property(Out, alias(user_output)),
        stream_property(Err, alias(user_error)),
        open_null_stream(Null),
        assertz(std_streams_(Out, Err, Null))
    ).

%   The wall-clock limit: the engine's watchdog (bridge/engine.py) raises the
%   Prolog signal usr1 in the calling thread once the call's deadline has
%   passed (and wakes a blocking wait); the handler throws the limit
%   exception if the current call is indeed past its deadline, so a late
%   signal meant for an earlier call is ignored.  No timer is set up per call.
:- on_signal(usr1, _, relnav_bridge:time_up).

time_up(_Signal) :-
    (   nb_current(relnav_call, Id), Id \== none,
        nb_current(relnav_deadline, d(Deadline, Secs, What, Id)),
        get_time(Now), Now >= Deadline - 0.005
    ->  throw(relnav_time_limit(Secs, What, Id))
    ;   true
    ).

%   Messages printed while a call runs (print_message/2 from user code, or
%   warnings raised on its behalf) are dropped: relnav's output is its own.
:- multifile user:message_hook/3.
user:message_hook(_, _, _) :-
    nb_current(relnav_call, Id), Id \== none.

%   halt/0,1 while a call runs is cancelled (the process goes on); the call
%   then reports it as an error of the user code that was running.
:- at_halt(halt_in_call).

halt_in_call :-
    (   nb_current(relnav_call, Id), Id \== none
    ->  prolog_current_frame(F),
        (   user_frame(F, 100000, M, PI) -> true ; M = none, PI = halt/1 ),
        nb_setval(relnav_halted, relnav_user_exception(M, PI, halt)),
        cancel_halt('relnav: halt/1 called by the code of a data file')
    ;   true
    ).

%   An exception raised while the code of a data module runs is recorded
%   where it is raised, before the stack unwinds, as user_raise(E, Module,
%   PI), PI the innermost predicate of data module Module on the stack (the
%   same term raised again on its way out keeps the record; any other
%   exception clears it).  error_result/3 reports an exception that matches
%   the record as the user code's.  The predicate is found from the stack,
%   so calls into data modules run with last-call optimisation off
%   (user_call/1), or the frame of a clause that ends in the raising call
%   would be gone.  The bridge's own limit exceptions are never recorded.
:- multifile user:prolog_exception_hook/4.
:- dynamic user:prolog_exception_hook/4.
user:prolog_exception_hook(E, _, Frame, _) :-
    nb_current(relnav_call, Id), Id \== none,
    \+ own_exception(E, Id),
    catch(note_raise(E, Frame), _, true),
    fail.

note_raise(E, Frame) :-
    (   user_frame(Frame, 100000, M, PI)
    ->  nb_setval(relnav_user_raise, user_raise(E, M, PI))
    ;   nb_current(relnav_user_raise, user_raise(E0, _, _)), E0 =@= E
    ->  true
    ;   nb_setval(relnav_user_raise, none)
    ).

%   own_exception(+E, +Id): E may be raised by the engine or the bridge in a
%   frame of user code (a limit, abort) and is not recorded as the user's.
%   The time limit only with the current call's Id: a user's throw of a
%   look-alike is the user's exception.
own_exception(E, _) :- var(E), !.
own_exception(relnav_time_limit(_, _, Id0), Id) :- Id0 == Id.
own_exception(inference_limit_exceeded, _) :- inference_limit_reached.
own_exception('$aborted', _).
own_exception(unwind(abort), _).

%   user_raised(+E, -M, -PI): E is the exception last raised by the code of
%   data module M (predicate PI) in the current call.
user_raised(E, M, PI) :-
    nb_current(relnav_user_raise, user_raise(E0, M, PI)),
    E0 =@= E.

%!  user_call(:Goal) is nondet.
%
%   Call Goal, code of a data module, contained: an exception it raises
%   (other than the bridge's own limit and abort exceptions) leaves as
%   `relnav_user_exception(Module, PI, E)`, so it is reported as the user
%   code's and never as one of relnav's own errors (see user_exception/2).
%   Last-call optimisation is off while Goal runs, so every frame of the
%   user's clauses stays on the stack and the raising predicate is found.
%   Relnav code calls the predicates of data modules through this (or, in
%   a loop that catches errors anyway, hands what it catches to
%   user_exception/2).

:- meta_predicate user_call(0).
user_call(Goal) :-
    user_call(Goal, Goal).

%   user_call(:Goal, :Blame): as user_call/1, with an exception attributed
%   to the data module's predicates that Blame calls (Goal may be relnav
%   code that runs Blame).
:- meta_predicate user_call(0, 0).
user_call(Goal, Blame) :-
    current_prolog_flag(last_call_optimisation, Old),
    setup_call_cleanup(set_prolog_flag(last_call_optimisation, false),
                       catch(Goal, E, user_exception(E, Blame)),
                       set_prolog_flag(last_call_optimisation, Old)).

%!  user_exception(+E, :Goal) is det.
%
%   Throw E, raised while Goal (a call into a data module) ran, as the user
%   code's: `relnav_user_exception(Module, PI, E)` with PI the predicate of
%   the data module that raised it (recorded by the exception hook), or
%   else the user's predicates Goal calls.  The bridge's own exceptions
%   (limits, abort, an exception already attributed) are thrown unchanged,
%   but only when relnav raised them: a term of theirs that the user's code
%   threw is the user's exception.

:- meta_predicate user_exception(+, 0).
user_exception(E, _) :-
    bridge_exception(E),
    relnav_raised(E), !,
    throw(E).
user_exception(E, _) :-
    user_raised(E, M, PI), !,
    throw_user_exception(M, PI, E).
user_exception(E, Goal) :-
    strip_module(Goal, M, G),
    goal_indicator(M, G, PI),
    throw_user_exception(M, PI, E).

%   throw_user_exception(+M, +PI, +E): throw relnav_user_exception(M, PI, E),
%   remembered as relnav's (relnav_raised/1) on its way through enclosing
%   containments.
throw_user_exception(M, PI, E) :-
    X = relnav_user_exception(M, PI, E),
    nb_setval(relnav_wrapped, X),
    throw(X).

%   relnav_raised(+E): E, one of bridge_exception/1's terms caught inside a
%   call, was raised by relnav or the engine, not thrown by the user's code
%   as a look-alike: an attribution made by throw_user_exception/3, the
%   current call's time limit, the engine's limit and abort exceptions.
%   relnav_limit/2 is raised outside the user's code, so never caught there.
relnav_raised(E) :- var(E), !.
relnav_raised(relnav_user_exception(M, PI, E)) :- !,
    nb_current(relnav_wrapped, X),
    X =@= relnav_user_exception(M, PI, E).
relnav_raised(relnav_time_limit(_, _, Id0)) :- !,
    nb_current(relnav_call, Id), Id \== none, Id0 == Id.
relnav_raised(relnav_limit(_, _)) :- !, fail.
relnav_raised(inference_limit_exceeded) :- !, inference_limit_reached.
relnav_raised(unwind(U)) :- !, U == abort.
relnav_raised(_).

%!  user_holds(:Goal) is nondet.
%
%   Call Goal, code of a data module, where an error it raises means that
%   it does not hold (a test of the background such as comparing an atom
%   with a number): Goal's solutions, and failure on an error(Formal, _)
%   other than a resource error.  Anything else Goal raises leaves through
%   user_exception/2, as the user code's.

:- meta_predicate user_holds(0).
user_holds(Goal) :-
    catch(Goal, E, ( user_error_fails(E, Goal), fail )).

%!  user_error_fails(+E, :Goal) is semidet.
%
%   Succeed if E, raised by Goal, is an error that only makes Goal false
%   (see user_holds/1); otherwise throw it as user_exception/2 does.

:- meta_predicate user_error_fails(+, 0).
user_error_fails(error(Formal, _), _) :-
    \+ Formal = resource_error(_), !.
user_error_fails(E, Goal) :-
    user_exception(E, Goal).

bridge_exception(E) :- var(E), !.
bridge_exception(relnav_user_exception(_, _, _)).
bridge_exception(relnav_time_limit(_, _, _)).
bridge_exception(relnav_limit(_, _)).
bridge_exception(inference_limit_exceeded).
bridge_exception('$aborted').
bridge_exception(unwind(_)).
bridge_exception(time_limit_exceeded).

%   goal_indicator(+M, +G, -PI): the predicate(s) of data module M that G
%   calls: one Name/Arity, or one_of(PIs) when G calls several rules of M
%   (a conjunction of literals), preferring predicates with rules (facts
%   cannot raise).
goal_indicator(M, G, PI) :-
    conj_literals(G, Ls0, []),
    foldl(own_clause_literals(M), Ls0, Ls, []),
    findall(N/A, ( member(L, Ls), callable(L), functor(L, N, A),
                   \+ sub_atom(N, 0, _, _, '$'), current_predicate(M:N/A) ), PIs0),
    sort(PIs0, PIs1),
    include(has_rules(M), PIs1, Rules),
    (   Rules = [PI] -> true
    ;   Rules = [_|_] -> PI = one_of(Rules)
    ;   PIs1 = [PI] -> true
    ;   PIs1 = [_|_] -> PI = one_of(PIs1)
    ;   callable(G), functor(G, N, A) -> PI = N/A
    ;   PI = unknown/0
    ).

%   own_clause_literals(+M, +L, -Ls0, ?Ls): a call of one of relnav's own
%   clauses in M (a '$...' predicate asserted there, e.g. a coverage query)
%   stands for the literals of its bodies.
own_clause_literals(M, L, Ls0, Ls) :-
    (   callable(L), functor(L, N, A), sub_atom(N, 0, _, _, '$'),
        functor(H, N, A), current_predicate(M:N/A)
    ->  findall(B, clause(M:H, B), Bs),
        foldl(body_literals, Bs, Ls0, Ls)
    ;   Ls0 = [L|Ls]
    ).

body_literals(B, L0, L) :- conj_literals(B, L0, L).

has_rules(M, N/A) :-
    functor(H, N, A),
    predicate_property(M:H, number_of_rules(R)), R > 0.

conj_literals(G, L0, L) :- var(G), !, L0 = L.
conj_literals(_:G, L0, L) :- !, conj_literals(G, L0, L).
conj_literals((A, B), L0, L) :- !, conj_literals(A, L0, L1), conj_literals(B, L1, L).
conj_literals((A ; B), L0, L) :- !, conj_literals(A, L0, L1), conj_literals(B, L1, L).
conj_literals('|'(A, B), L0, L) :- !, conj_literals(A, L0, L1), conj_literals(B, L1, L).
conj_literals((A -> B), L0, L) :- !, conj_literals(A, L0, L1), conj_literals(B, L1, L).
conj_literals(\+ A, L0, L) :- !, conj_literals(A, L0, L).
conj_literals(G, [G|L], L).

%   user_frame(+Frame, +MaxUp, -Module, -PI): the innermost frame from Frame
%   up (at most MaxUp parents) running a predicate of a data module.
user_frame(Frame, N, M, PI) :-
    N > 0,
    (   prolog_frame_attribute(Frame, predicate_indicator, M0:PI0),
        is_data_module(M0),
        \+ ( PI0 = N0/_, sub_atom(N0, 0, _, _, '$') )   % relnav's own clauses in the module
    ->  M = M0, PI = PI0
    ;   prolog_frame_attribute(Frame, parent, Parent),
        N1 is N - 1,
        user_frame(Parent, N1, M, PI)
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

run(Runner, Module, Goal, Names, Out) :-
    (   is_data_module(Module)
    ->  user_call(run_(Runner, Module, Goal, Names, Out), Module:Goal)
    ;   run_(Runner, Module, Goal, Names, Out)
    ).

run_(solve(Max), Module, Goal, Names, Answers) :-
    collect(Module, Goal, Names, Max, Answers).
run_(count, Module, Goal, _, N) :-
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

%   ok_json(+Out, -Json) is det.
%
%   Json is the text `{"ok": Encoded}` with Encoded the JSON encoding of
%   Out (see the module documentation), written directly as text pieces: every bridge answer goes
%   through here, and this is several times faster than building dicts for
%   library(http/json) (which relnav does not load: it costs start-up time).

ok_json(Out, Json) :-
    json_depth(D),
    jt(Out, D, Pieces, ['}']),
    atomics_to_string(['{"ok":'|Pieces], Json).

%   json_depth(-D): the JSON nesting an answer may use before its subterms
%   are sent flat (Python's json decoder recurses, and its recursion limit
%   is about 1000, part of it already used by the caller's stack).
json_depth(400).

jt(X, D, T0, T) :-
    (   atom(X)
    ->  (   json_constant(X)
        ->  T0 = ['{"a":'|T1], jstr(X, T1, ['}'|T])
        ;   X == []
        ->  T0 = ['[]'|T]
        ;   jstr(X, T0, T)
        )
    ;   compound(X)
    ->  jt_compound(X, D, T0, T)
    ;   number(X)
    ->  jnum(X, S), T0 = [S|T]
    ;   var(X)
    ->  format(atom(N), '~p', [X]), T0 = ['{"v":'|T1], jstr(N, T1, ['}'|T])
    ;   string(X)
    ->  T0 = ['{"s":'|T1], jstr(X, T1, ['}'|T])
    ;   X == []
    ->  T0 = ['[]'|T]
    ;   format(atom(A), '~q', [X]), jstr(A, T0, T)         % blobs
    ).

jt_compound('$VAR'(N), _, ['{"v":'|T0], T) :- !,
    (   atom(N) -> Name = N ; format(atom(Name), '_G~w', [N]) ),
    jstr(Name, T0, ['}'|T]).
jt_compound(answer(Pairs), D, ['{'|T0], T) :- !, D1 is D - 1, jpairs(Pairs, D1, T0, T).
jt_compound(X, D, T0, T) :- is_dict(X), !,
    dict_pairs(X, Tag, Pairs),
    jt_compound(dict(Tag, Pairs), D, T0, T).
jt_compound(X, D, ['{"p":['|T0], T) :- D =< 2, !, jflat(X, T0, [']}'|T]).
jt_compound(L, D, ['['|T0], T) :- L = [_|_], is_list(L), !, D1 is D - 1, jlist(L, D1, T0, [']'|T]).
jt_compound(C, D, ['{"f":'|T0], T) :-
    compound_name_arguments(C, Name, Args),
    jstr(Name, T0, [',"a":['|T1]),
    D1 is D - 2,
    jlist(Args, D1, T1, [']}'|T]).

jlist([], _, T, T).
jlist([X|Xs], D, T0, T) :- jt(X, D, T0, T1), jlist_rest(Xs, D, T1, T).
jlist_rest([], _, T, T).
jlist_rest([X|Xs], D, [','|T0], T) :- jt(X, D, T0, T1), jlist_rest(Xs, D, T1, T).

jpairs([], _, ['}'|T], T).
jpairs([K-V|Ps], D, T0, T) :- jstr(K, T0, [':'|T1]), jt(V, D, T1, T2), jpairs_rest(Ps, D, T2, T).
jpairs_rest([], _, ['}'|T], T).
jpairs_rest([K-V|Ps], D, [','|T0], T) :-
    jstr(K, T0, [':'|T1]), jt(V, D, T1, T2), jpairs_rest(Ps, D, T2, T).

%   jflat(+Term, -Pieces, ?Tail): Term as the flat prefix node list of the
%   module documentation (compound and list nodes, then their arguments).
jflat(X, T0, T) :-
    (   is_dict(X)
    ->  dict_pairs(X, Tag, Pairs),
        jflat(dict(Tag, Pairs), T0, T)
    ;   compound(X), X \= '$VAR'(_), \+ X = answer(_)
    ->  (   is_list(X)
        ->  length(X, N),
            T0 = ['{"l":', N, '}'|T1],
            jflat_args(X, T1, T)
        ;   compound_name_arguments(X, Name, Args),
            length(Args, N),
            jstr(Name, T2, [',"n":', N, '}'|T1]),
            T0 = ['{"c":'|T2],
            jflat_args(Args, T1, T)
        )
    ;   jt(X, 1, T0, T)
    ).

jflat_args([], T, T).
jflat_args([X|Xs], [','|T0], T) :- jflat(X, T0, T1), jflat_args(Xs, T1, T).

jnum(X, S) :-
    (   integer(X) -> S = X
    ;   X =:= inf -> S = 'Infinity'
    ;   X =:= -inf -> S = '-Infinity'
    ;   X =\= X -> S = 'NaN'
    ;   S = X
    ).

% A JSON string: plain text is quoted as is, anything else escaped.
jstr(A, ['"', A, '"'|T], T) :- plain_text(A), !.
jstr(A, ['"', S, '"'|T], T) :-
    atom_codes(A, Cs),
    phrase(json_escaped(Cs), Es),
    string_codes(S, Es).

json_escaped([]) --> [].
json_escaped([C|Cs]) --> json_char(C), json_escaped(Cs).

json_char(0'") --> !, "\\\"".
json_char(0'\\) --> !, "\\\\".
json_char(0'\n) --> !, "\\n".
json_char(0'\t) --> !, "\\t".
json_char(C) --> { C < 32 }, !,
    { format(codes(Hex), '\\u~|~`0t~16r~4+', [C]) }, Hex.
json_char(C) --> [C].

%   dict_json(+Dict, -Json): the JSON text of an error dict (values: dicts,
%   numbers, null, true/false, atoms and strings as JSON strings).
dict_json(Dict, Json) :-
    djson(Dict, Pieces, []),
    atomics_to_string(Pieces, Json).

djson(D, ['{'|T0], T) :- is_dict(D), !,
    dict_pairs(D, _, Pairs),
    dpairs(Pairs, T0, ['}'|T]).
djson(X, [S|T], T) :- number(X), !, jnum(X, S).
djson(X, [X|T], T) :- memberchk(X, [null, true, false]), !.
djson(X, T0, T) :- atom(X), !, jstr(X, T0, T).
djson(X, T0, T) :- string(X), !, atom_string(A, X), jstr(A, T0, T).
djson(X, T0, T) :- format(atom(A), '~q', [X]), jstr(A, T0, T).

dpairs([], T, T).
dpairs([K-V|Ps], T0, T) :-
    jstr(K, T0, [':'|T1]), djson(V, T1, T2),
    (   Ps == [] -> T2 = T ; T2 = [','|T3], dpairs(Ps, T3, T) ).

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

%   error_result(+Error, +Context, -Result): the JSON error of an exception
%   that reached the bridge.  Context is the list of the call's module and
%   arguments: for an abort/0 (which raises no catchable hook), the data
%   modules named there are the user code that was running.

error_result(E, _, Result) :-
    nonvar(E),
    user_raised(E, M, PI), !,               % before relnav's own terms, which user code may throw
    user_result(M, PI, E, Result).
error_result(relnav_limit(Limit, Goal), Context, _{error: _{kind: resource, limit: inferences, message: Msg,
                                                       file: File}}) :- !,
    limit_file(Context, File, In),
    format(string(Msg), "inference limit of ~D exceeded~w while answering: ~w", [Limit, In, Goal]).
error_result(relnav_time_limit(Secs, Goal, _), Context, _{error: _{kind: resource, limit: seconds, message: Msg,
                                                           file: File}}) :- !,
    limit_file(Context, File, In),
    format(string(Msg), "wall-clock limit of ~w s exceeded~w while answering: ~w", [Secs, In, Goal]).
error_result(inference_limit_exceeded, Context, _{error: _{kind: resource, limit: inferences, message: Msg,
                                                          file: File}}) :- !,
    limit_file(Context, File, In),
    format(string(Msg), "inference limit exceeded~w", [In]).
error_result(relnav_unencodable(E), _, _{error: _{kind: prolog, message: Msg}}) :- !,
    (   E = error(resource_error(R), _)
    ->  format(string(Msg), "the answer is too large to send (Prolog ran out of ~w)", [R])
    ;   message_string(E, M0),
        format(string(Msg), "the answer cannot be sent to Python: ~w", [M0])
    ).
error_result(relnav_failed(Goal), _, _{error: _{kind: prolog, message: Msg, term: TermText}}) :- !,
    format(string(Msg), "goal failed: ~q (with an output argument added)", [Goal]),
    format(string(TermText), '~q', [Goal]).
error_result(relnav_user_exception(M, PI, E), _, Result) :- !,
    user_result(M, PI, E, Result).
error_result(Abort, Context, Result) :-
    aborted(Abort), !,
    (   sub_term(M, Context), atom(M), is_data_module(M) -> true ; M = none ),
    user_result(M, abort/0, abort, Result).
error_result(relnav_error(Kind, File, Line, Message, TermText), _,
             _{error: _{kind: Kind, file: File, line: Line, message: Message, term: TermText}}) :- !.
error_result(Error, _, _{error: _{kind: prolog, message: Msg, term: TermText}}) :-
    message_string(Error, Msg0),
    shorten(Msg0, Msg),
    format(string(TermText0), '~W', [Error, [quoted(true), max_depth(20), portray(false)]]),
    shorten(TermText0, TermText).

%   shorten(+Text, -Short): at most 1000 characters of Text (messages can
%   quote whole terms).
shorten(Text, Short) :-
    (   string_length(Text, L), L > 1000
    ->  sub_string(Text, 0, 1000, _, S0), string_concat(S0, "...", Short)
    ;   Short = Text
    ).

%   limit_file(+Context, -File, -In): the file relnav_read was reading when the
%   limit was hit, or the user's file whose code the call ran (a data module
%   named in the call, as for abort/0), or null; In is the phrase for the
%   message.
limit_file(Context, File, In) :-
    (   nb_current(relnav_reading, F), F \== none
    ->  File = F, In = " while reading this file"
    ;   sub_term(M, Context), atom(M), is_data_module(M), data_file(M, File0)
    ->  File = File0, In = " in the code of this file"
    ;   File = null, In = ""
    ).

aborted(E) :- E == '$aborted'.
aborted(unwind(abort)).

user_result(M, PI, E, _{error: _{kind: user, file: File, module: M, predicate: PIText,
                                 message: Msg, term: TermText}}) :-
    (   data_file(M, File0) -> File = File0 ; File = null ),
    (   PI = one_of(PIs)
    ->  atomic_list_concat_q(PIs, PIText)
    ;   format(string(PIText), '~q', [PI])
    ),
    format(string(TermText), '~W', [E, [quoted(true), max_depth(10), portray(false)]]),
    (   string_length(TermText, L), L > 500
    ->  sub_string(TermText, 0, 500, _, T0), string_concat(T0, "...", Shown)
    ;   Shown = TermText
    ),
    (   E == abort
    ->  Verb = "called abort/0:", What = "this file's code", Shown1 = "the call was aborted"
    ;   E == halt
    ->  Verb = "called halt/1:", format(string(What), "the code of ~w", [PIText]),
        Shown1 = "halting was cancelled"
    ;   E = error(resource_error(_), _)
    ->  Verb = "ran out of a Prolog resource:", format(string(What), "the code of ~w", [PIText]),
        message_string(E, Full),
        split_string(Full, "\n", " ", [Shown1|_])
    ;   Verb = "raised", format(string(What), "the code of ~w", [PIText]), Shown1 = Shown
    ),
    (   File == null, M \== none
    ->  format(string(Msg), "~w (data module ~q) ~w ~w", [What, M, Verb, Shown1])
    ;   format(string(Msg), "~w ~w ~w", [What, Verb, Shown1])
    ).

atomic_list_concat_q(PIs, Text) :-
    maplist(pi_text, PIs, Ts),
    atomic_list_concat(Ts, ' or ', A),
    atom_string(A, Text).

pi_text(PI, T) :- format(string(T), '~q', [PI]).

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
    set_prolog_flag(Module:unknown, fail),
    (   is_data_module(Module) -> true ; assertz(is_data_module(Module)) ).

:- dynamic is_data_module/1, data_file/2.

%!  note_data_file(+Module, +File) is det.
%
%   Record that the clauses of data module Module come from File: errors
%   raised by that code name File.

note_data_file(Module, File) :-
    must_be(atom, Module),
    must_be(atom, File),
    retractall(data_file(Module, _)),
    assertz(data_file(Module, File)).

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

%!  forget_module(+Module) is det.
%
%   Drop the bridge's records of Module (its owned predicates, that it is a
%   data module and the file its code came from), once its predicates are
%   gone.  Module names are never reused (Engine.new_module counts up).

forget_module(Module) :-
    must_be(atom, Module),
    retractall(owned(Module, _)),
    retractall(is_data_module(Module)),
    retractall(data_file(Module, _)).
