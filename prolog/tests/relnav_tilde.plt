% plunit tests of relnav_tilde (coverage counting) and relnav_policy.
% Run: cd prolog/tests && swipl -g run_tests -t halt relnav_tilde.plt

:- use_module('../relnav_bridge').
:- use_module('../relnav_read').
:- use_module('../relnav_tilde').
:- use_module('../relnav_policy').
:- use_module(library(plunit)).

mach(D) :-
    D = plt_mach,
    tilde_new_data(D, [fix, sendback, ok]),
    tilde_load_kb_text(D).

tilde_load_kb_text(D) :-
    tmp_file_stream(text, F, S),
    forall(member(M-(C-Fs), [1-(sendback-[worn(gear), worn(engine)]), 2-(ok-[]),
                              3-(fix-[worn(gear)]), 4-(sendback-[worn(engine)])]),
           ( format(S, "begin(model(~w)).~n~w.~n", [M, C]),
             forall(member(X, Fs), format(S, "~q.~n", [X])),
             format(S, "end(model(~w)).~n", [M]) )),
    close(S),
    tilde_load_kb(F, D, none, _),
    tmp_file_stream(text, B, S2),
    format(S2, "not_replaceable(engine).~nreplaceable(gear).~nbroken(X) :- worn(X), not_replaceable(X).~n", []),
    close(S2),
    tilde_load_bg(B, D).

:- begin_tests(relnav_tilde).

test(load_models) :-
    mach(D),
    tilde_examples(D, Rows),
    length(Rows, 4),
    tilde_keyed(D, K), msort(K, KS),
    assertion(KS == [broken/1, worn/1]).

test(score_counts) :-
    mach(D),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    tilde_node_counts(D, 1, C0), assertion(C0 == [1, 2, 1]),
    tilde_score(D, 1, [], [[worn('$VAR'(1))], [broken('$VAR'(1))]], Cs),
    assertion(Cs == [[1, 2, 0], [0, 2, 0]]),
    tilde_score(D, 1, [worn('$VAR'(1))], [[not_replaceable('$VAR'(1))]], Cs2),
    assertion(Cs2 == [[0, 2, 0]]).

test(split) :-
    mach(D),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    tilde_split(D, 1, [], [worn('$VAR'(1))], 2, 3, Y-N),
    assertion(Y == [1, 2, 0]), assertion(N == [0, 0, 1]),
    tilde_node_counts(D, 3, N3), assertion(N3 == [0, 0, 1]).

test(classify) :-
    mach(D),
    tilde_classify(D, [r([worn('$VAR'(1)), not_replaceable('$VAR'(1))], 2),
                       r([worn('$VAR'(1))], 1), r([], 3)], [1, 2, 3, 4], Cs),
    assertion(Cs == [2, 3, 1, 2]).

test(native_count) :-
    mach(D),
    tilde_native_count(D, [1, 2, 3, 4], [worn('$VAR'(1))], N),
    assertion(N == 3).

test(unterminated, throws(relnav_error(input, _, 1, _, _))) :-
    tilde_new_data(plt_bad, [a]),
    tmp_file_stream(text, F, S),
    format(S, "begin(model(1)).~na.~n", []), close(S),
    tilde_load_kb(F, plt_bad, none, _).

test(clause_text) :-
    tilde_clause_texts([(p('$VAR'('X'), '$VAR'('Y')) :- q('$VAR'('X')))], [T]),
    assertion(T == "p(X, _) :- q(X).").

test(policy_decide) :-
    M = plt_policy,
    relnav_bridge:data_module(M),
    relnav_bridge:add_module_facts(M,
        [ (policy_leaf(S, 1) :- tilde_fact(in(_), S)),
          (leaf_action(S, 1, go(X)) :- tilde_fact(con(_, X), S)),
          tilde_fact(F, [F|_]),
          (tilde_fact(F, [_|T]) :- tilde_fact(F, T)) ]),
    policy_decide(M, [in(a), con(a, c), con(a, b)], L, As),
    assertion(L == 1), assertion(As == [go(b), go(c)]),
    policy_decide(M, [], L0, As0),
    assertion(L0 == 0), assertion(As0 == []).

test(score_error_not_covered) :-
    mach(D),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    % worn(A), A > 3 raises a type error on every example with a worn part
    tilde_score(D, 1, [], [[worn('$VAR'(1)), '$VAR'(1) > 3], [worn('$VAR'(1))]], Cs),
    assertion(Cs == [[0, 0, 0], [1, 2, 0]]).

test(score_keeps_inference_limit) :-
    mach(D),
    tilde_add_background(D, [(spin('$VAR'('X')) :- worn('$VAR'('X')), spin('$VAR'('X')))]),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    call_with_inference_limit(tilde_score(D, 1, [], [[spin('$VAR'(1))]], _), 100000, R),
    assertion(R == inference_limit_exceeded).

test(empty_kb_names_last_line, throws(relnav_error(input, _, 2, _, _))) :-
    tilde_new_data(plt_empty, [a]),
    tmp_file_stream(text, F, S),
    format(S, "% nothing~n% here~n", []), close(S),
    tilde_load_kb(F, plt_empty, none, _).

:- end_tests(relnav_tilde).
