:- use_module('../relnav_tr').

% Program module p_tr and belief module b_tr, set up per test.
setup_prog :-
    cleanup_prog,
    maplist([F]>>assertz(p_tr:F),
            [ tr_program(top), tr_program(sub(_)),
              tr_rule(top, 1, done, nil),
              tr_rule(top, 2, (alarm, level(L), L > 3), durative(flee)),
              tr_rule(top, 3, target(T), call(sub(T))),
              tr_rule(sub(X), 1, at(X), nil),
              tr_rule(sub(X), 2, true, durative(go(X))),
              tr_program(loop), tr_rule(loop, 1, true, call(loop)),
              tr_features(nnp, [a, b]),
              tr_proto(nnp, 1, [0.0, 0.0]), tr_proto(nnp, 2, [2.0, 0.0]),
              tr_proto(nnp, 3, [0.0, 4.0]) ]).
cleanup_prog :-
    forall(member(M, [p_tr, b_tr]),
           forall(member(N/A, [tr_program/1, tr_rule/4, tr_features/2, tr_proto/3,
                               done/0, alarm/0, level/1, target/1, at/1, val/2]),
                  ( functor(H, N, A), dynamic(M:N/A), retractall(M:H) ))).
beliefs(Fs) :- maplist([F]>>assertz(b_tr:F), Fs).

:- begin_tests(tr_step, [setup(setup_prog), cleanup(cleanup_prog)]).

test(descends_with_bindings, [setup((setup_prog, beliefs([target(r1)])))]) :-
    tr_step(p_tr, b_tr, top, 8, P),
    assertion(P == [step(top, 3, call(sub(r1))), step(sub(r1), 2, durative(go(r1)))]).
test(caller_interrupts, [setup((setup_prog, beliefs([target(r1), alarm, level(5)])))]) :-
    tr_step(p_tr, b_tr, top, 8, P),
    assertion(P == [step(top, 2, durative(flee))]).
test(arithmetic_condition_fails, [setup((setup_prog, beliefs([target(r1), alarm, level(2)])))]) :-
    tr_step(p_tr, b_tr, top, 8, [step(top, 3, _)|_]).
test(no_rule, [setup(setup_prog)]) :-
    tr_step(p_tr, b_tr, top, 8, P),
    assertion(P == [no_rule(top)]).
test(cycle, [setup(setup_prog)]) :-
    tr_step(p_tr, b_tr, loop, 8, P),
    assertion(P == [step(loop, 1, call(loop)), cycle(loop)]).
test(undefined_beliefs_are_false, [setup(setup_prog), fail]) :-
    tr_holds(p_tr, module(b_tr), no_such_belief(_)).
% A belief atom is looked up among the belief module's own dynamic facts: a
% module-qualified atom is refused (user:G would run any dynamic predicate of
% user, such as pyswip's pyrun/2), and a dynamic predicate the belief module
% only inherits is not one of its facts.
test(qualified_belief_is_refused, [ setup((setup_prog, assertz(user:relnav_tr_probe(a)))),
                                    cleanup(retractall(user:relnav_tr_probe(_))),
                                    error(domain_error(unqualified_belief, user:relnav_tr_probe(_))) ]) :-
    tr_holds(p_tr, module(b_tr), user:relnav_tr_probe(_)).
test(qualified_belief_with_at_is_refused, [ setup(setup_prog),
                                            error(domain_error(unqualified_belief, _)) ]) :-
    tr_holds(p_tr, module(b_tr), @(relnav_tr_probe(_), user)).
test(inherited_dynamic_predicate_is_no_belief, [ setup((setup_prog, assertz(user:relnav_tr_probe(a)))),
                                                 cleanup(retractall(user:relnav_tr_probe(_))),
                                                 fail ]) :-
    tr_holds(p_tr, module(b_tr), relnav_tr_probe(_)).

:- end_tests(tr_step).

:- begin_tests(tr_nn, [setup(setup_prog), cleanup(cleanup_prog)]).

test(nearest, [setup((setup_prog, beliefs([val(a, 1.9), val(b, 0.0)])))]) :-
    nb_setval(relnav_tr_nn, []),
    tr_holds(p_tr, module(b_tr), nn(nnp, 2)).
test(tie_goes_to_the_higher_node, [setup((setup_prog, beliefs([val(a, 1.0), val(b, 0.0)])))]) :-
    nb_setval(relnav_tr_nn, []),
    tr_holds(p_tr, module(b_tr), nn(nnp, R)),
    assertion(R == 1).

:- end_tests(tr_nn).

:- begin_tests(tr_analysis).

model(M) :-
    M = m_tr,
    forall(member(N/A, [fluent/1, constraint/1, init/1, action/4,
                        tr_rule/4, tr_program/1]),
           ( functor(H, N, A), dynamic(M:N/A), retractall(M:H) )),
    maplist([F]>>assertz(M:F),
            [ fluent(holding), fluent(near),
              init([]),
              action(approach, true, [near], []),
              action(pick, near, [holding], []),
              tr_program(g),
              tr_rule(g, 1, holding, nil),
              tr_rule(g, 2, near, durative(pick)),
              tr_rule(g, 3, true, durative(approach)) ]).

test(regression_holds) :-
    model(M),
    tr_check_regression(M, M, g, V),
    assertion(V == []),
    tr_check_complete(M, M, g, U),
    assertion(U == []).
test(planted_violation) :-
    model(M),
    retract(M:tr_rule(g, 3, true, durative(approach))),
    assertz(M:tr_rule(g, 3, true, durative(pick))),
    tr_check_regression(M, M, g, V),
    assertion(V = [violation(3, durative(pick), [], inapplicable)]).
test(reachable_states) :-
    model(M),
    tr_model_states(M, reachable, S),
    assertion(S == [[], [holding, near], [near]]).

:- end_tests(tr_analysis).

:- begin_tests(tr_relational).

% A corridor a - b - c with the goal at c, as an explicit model; the program is relational.
rel(M) :-
    M = r_tr,
    forall(member(N/A, [state/2, next/3, init/1, tr_rule/4, tr_program/1, tr_define/2]),
           ( functor(H, N, A), dynamic(M:N/A), retractall(M:H) )),
    maplist([F]>>assertz(M:F),
            [ state(a, [in(a), con(a, b)]),
              state(b, [in(b), con(b, a), con(b, c), goal(c)]),
              state(c, [in(c), con(c, b), at_goal]),
              next(a, go(a, b), b), next(b, go(b, a), a), next(b, go(b, c), c),
              next(c, go(c, b), b),
              tr_program(nav),
              tr_rule(nav, 1, at_goal, nil),
              tr_rule(nav, 2, (in(X), con(X, Y), goal(Y)), durative(go(X, Y))),
              tr_rule(nav, 3, (in(X), con(X, Y), n_doors(X, 1)), durative(go(X, Y))),
              tr_define(n_doors(X, N), aggregate_all(count, con(X, _), N)) ]).

test(defined_predicate_with_aggregate) :-
    rel(M),
    tr_holds(M, state([in(a), con(a, b)]), n_doors(a, N)),
    assertion(N == 1).
test(all_alternatives_of_the_active_rule) :-
    rel(M),
    tr_actions(M, state([in(b), con(b, a), con(b, c), goal(c)]), nav, I, As),
    assertion(I-As == 2-[durative(go(b, c))]),
    assertion(\+ tr_actions(M, state([in(q), con(q, r), con(q, s)]), nav, _, _)).
test(explicit_model_regression_and_completeness) :-
    rel(M),
    tr_check_regression(M, M, nav, V),
    assertion(V == []),
    tr_check_complete(M, M, nav, U),
    assertion(U == []).
test(explicit_model_finds_a_violation) :-
    rel(M),
    retract(M:tr_rule(nav, 2, _, _)),
    assertz(M:tr_rule(nav, 2, (in(X), con(X, Y), goal(Y)), durative(go(X, X)))),
    tr_check_regression(M, M, nav, V),
    assertion(V = [violation(2, durative(go(b, b)), _, inapplicable)]).

:- end_tests(tr_relational).
