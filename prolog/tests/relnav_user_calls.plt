/*  Every call relnav's Prolog code makes into a data module (the clauses of a
    user's policy, background, domain or program file) is contained: it runs
    through relnav_bridge:user_call/1 or user_holds/1, or inside a catch/3
    whose recovery hands the exception to relnav_bridge:user_exception/2 or
    user_error_fails/2, so that whatever user code raises is reported as the
    user file's and never as one of relnav's own errors.

    The test walks the bodies of every clause of relnav's modules and lists
    the goals `Module:Goal` with Module unknown at compile time (a data
    module) that are called outside that containment.  The only ones allowed
    are lookups of predicates that hold facts only, by construction (relnav
    loads those files with facts_only, or adds the facts itself): they cannot
    run user code.
*/
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- prolog_load_context(directory, D),
   atom_concat(D, '/..', P),
   asserta(user:file_search_path(relnav, P)).
:- use_module(relnav(relnav_bridge)).
:- use_module(relnav(relnav_read)).
:- forall(( member(F, [relnav_ace_read, relnav_clause_text, relnav_coverage, relnav_data_lib,
                       relnav_policy, relnav_rmdp, relnav_tilde, relnav_tilde_data, relnav_tr,
                       relnav_world]) ),
          use_module(relnav(F))).

%   fact_only(?Name/Arity): predicates of data modules that hold facts only.
fact_only(action/4).            % domain files: RMDP declarations (read facts_only)
fact_only(value_rule/2).
fact_only(absorbing/1).
fact_only(constraint/1).
fact_only(fluent/1).
fact_only(success_probability/1).   % world module: added by relnav_world
fact_only(tr_rule/4).           % T-R program modules: the program's facts
fact_only(tr_features/2).
fact_only(tr_define/2).
fact_only(tr_proto/3).
fact_only(init/1).              % T-R action models: facts
fact_only(state/2).
fact_only(next/3).
fact_only(tilde_state_fact/2).  % asserted by relnav_policy itself

%   contained_site(?Module:Name/Arity): clauses whose calls into a data module
%   are contained by every caller.
contained_site(relnav_bridge:run_/5).          % run/5 contains it (user_exception/2) for a data module
contained_site(relnav_bridge:collect/5).       % (the same call, one level down)
contained_site(relnav_coverage:count_covered/4).  % only called inside score_candidate/6's catch/3,
                                               % whose recovery is not_covered/2
contained_site(relnav_coverage:tilde_native_count/4). % the benchmarks' bare reference query
contained_site(relnav_tr:belief/2).            % calls dynamic predicates only (beliefs relnav asserts)

uncontained(Where) :-
    member(M, [relnav_ace_read, relnav_clause_text, relnav_coverage, relnav_policy,
               relnav_rmdp, relnav_tilde, relnav_tilde_data, relnav_tr, relnav_world,
               relnav_read, relnav_bridge]),
    current_predicate(M:N/A),
    functor(H, N, A),
    \+ predicate_property(M:H, imported_from(_)),
    \+ contained_site(M:N/A),
    clause(M:H, B),
    walk(B, Bad),
    Where = M:N/A-Bad.

walk(G, _) :- var(G), !, fail.
walk((A, B), X) :- !, ( walk(A, X) ; walk(B, X) ).
walk((A ; B), X) :- !, ( walk(A, X) ; walk(B, X) ).
walk((A -> B), X) :- !, ( walk(A, X) ; walk(B, X) ).
walk((A *-> B), X) :- !, ( walk(A, X) ; walk(B, X) ).
walk(\+ A, X) :- !, walk(A, X).
walk(catch(G, _, R), X) :- !,
    (   contained_by(R) -> fail ; ( walk(G, X) ; walk(R, X) ) ).
walk(M:G, X) :- var(M), !,
    (   var(G) -> X = var
    ;   functor(G, N, A), ( fact_only(N/A) -> fail ; X = N/A )
    ).
walk(M:G, X) :- atom(M), !,
    (   memberchk(G, [user_call(_), user_holds(_)]) -> fail ; walk(G, X) ).
walk(G, _) :- memberchk(G, [user_call(_), user_holds(_)]), !, fail.
walk(G, X) :-
    meta_goal(G, Sub), !,
    member(S, Sub), walk(S, X).

contained_by(R) :-
    sub_term(T, R), nonvar(T),
    ( T = user_exception(_, _) ; T = user_error_fails(_, _) ; T = not_covered(_, _) ), !.

meta_goal(findall(_, G, _), [G]).
meta_goal(findall(_, G, _, _), [G]).
meta_goal(findnsols(_, _, G, _), [G]).
meta_goal(forall(A, B), [A, B]).
meta_goal(aggregate_all(_, G, _), [G]).
meta_goal(aggregate_all(_, _, G, _), [G]).
meta_goal(once(G), [G]).
meta_goal(ignore(G), [G]).
meta_goal(call(G), [G]).
meta_goal(setup_call_cleanup(S, G, C), [S, G, C]).
meta_goal(call_cleanup(G, C), [G, C]).
meta_goal(with_output_to(_, G), [G]).
meta_goal(call_with_inference_limit(G, _, _), [G]).
meta_goal(call_with_depth_limit(G, _, _), [G]).
meta_goal(bounded_call(G, _, _), [G]).

:- begin_tests(relnav_user_calls).

test(every_call_into_a_data_module_is_contained) :-
    findall(W, uncontained(W), Ws0),
    sort(Ws0, Ws),
    assertion(Ws == []).

test(the_scan_sees_an_uncontained_call) :-
    walk(( true, findall(X, Data:bg(X), _) ), Bad), Bad == bg/1,
    \+ walk(catch(Data:bg(_), E, relnav_bridge:user_exception(E, Data:bg(_))), _),
    \+ walk(relnav_bridge:user_holds(Data:bg(_)), _),
    ignore(Data = x).

:- end_tests(relnav_user_calls).
