:- use_module('../relnav_bridge').
:- use_module('../relnav_rmdp').

:- begin_tests(oi_subsumption).

test(object_identity_blocks_equal_constants, [fail]) :-
    oi_subsumes_state([con(X, Y)], [con(a, a)]), X-Y = _.
test(distinct_constants_match) :-
    oi_subsumes_state([con(_, _)], [con(a, b)]).
test(shared_variable_joins) :-
    oi_subsumes_state([in(R), con(R, R1), hPass(R1)], [in(r5), con(r5, r4), hPass(r4)]).
test(shared_variable_join_fails, [fail]) :-
    oi_subsumes_state([in(R), con(R, R1), hPass(R1)], [in(r5), con(r4, r5), hPass(r4)]).
test(two_variables_need_two_objects, [fail]) :-
    oi_subsumes_state([p(_), p(_)], [p(a)]).
test(variable_differs_from_constants_of_the_conjunction, [fail]) :-
    oi_subsumes_state([p(_), q(a)], [p(a), q(a)]).
test(inequality_constraint) :-
    oi_subsumes_state([con(X, Y), X \= Y], [con(a, b)]).
test(empty_conjunction_subsumes_everything) :-
    oi_subsumes_state([], [p(a)]).
test(all_substitutions, all(X-Y == [a-b, b-c])) :-
    oi_subsumes([con(X0, Y0)], [A]>>member(A, [con(a, b), con(b, c), con(d, d)]), S),
    member(V1=X, S), V1 == X0, member(V2=Y, S), V2 == Y0.

:- end_tests(oi_subsumption).

:- begin_tests(grounding).

setup_chain(D, W) :-
    D = plt_chain_domain, W = plt_chain_world,
    relnav_bridge:data_module(D), relnav_bridge:data_module(W),
    relnav_bridge:set_module_facts(D,
        [ fluent(at/1),
          action(step(X, Y), 0.5, [at(X), link(X, Y)], [at(Y)]),
          value_rule(1, [at(c)]),
          value_rule(0, []),
          absorbing([at(c)])
        ]),
    relnav_bridge:set_module_facts(W, [link(a, b), link(b, c), link(b, a)]).

test(chain_ground_mdp) :-
    setup_chain(D, W),
    tmp_file(ground, F),
    ground_mdp(D, W, [[at(a)]], F, Counts),
    read_file_to_string(F, S, []),
    delete_file(F),
    assertion(Counts == counts(3, 3, 6)),
    % from b (state 1): step(b, a) (action 1) back to a, step(b, c) (action 2) into c
    % (rewarded with the value of c, 1)
    assertion(sub_string(S, _, _, _, "T 2\n1 1\n1 2\n0 2\n0.5 0.5\n")),
    assertion(sub_string(S, _, _, _, "S 1\n[at(c)]\n1\n1\n")).

test(absorbing_state_has_no_actions) :-
    setup_chain(D, W),
    \+ \+ absorbing_state(D, W, [at(c)]),
    \+ absorbing_state(D, W, [at(b)]).

test(value_rules_take_the_maximum) :-
    setup_chain(D, W),
    state_value(D, W, [at(c)], V1), assertion(V1 == 1),
    state_value(D, W, [at(a)], V0), assertion(V0 == 0).

:- end_tests(grounding).
