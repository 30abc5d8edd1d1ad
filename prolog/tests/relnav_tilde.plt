% plunit tests of the tree learner's modules (relnav_tilde_data, relnav_ace_read,
% relnav_coverage, relnav_clause_text, through the relnav_tilde facade) and relnav_policy.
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

test(kb_errors_name_the_settings) :-
    tmp_file_stream(text, F, S),
    format(S, "begin(model(1)).~nz.~nend(model(1)).~n", []), close(S),
    tilde_new_data(plt_ctx, [a]),
    catch(tilde_load_kb(F, plt_ctx, none, _), E0, true),
    assertion(E0 = relnav_error(input, F, 2, "class z is not in classes/1 [a]", _)),
    tilde_new_data(plt_ctx, [a]),
    catch(tilde_load_kb(F, plt_ctx, none, settings('x.s', 4), _), E1, true),
    assertion(E1 = relnav_error(input, F, 2, "class z is not in classes/1 [a]; classes/1 is at x.s:4", _)),
    tilde_new_data(plt_ctx, []),
    catch(tilde_load_kb(F, plt_ctx, none, settings('x.s', 0), _), E2, true),
    E2 = relnav_error(input, F, 1, Msg, _),
    assertion(sub_string(Msg, _, _, 0, "nor a predict/1 target; the settings are x.s")).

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

tmp_text(Text, F) :-
    tmp_file_stream(text, F, S),
    format(S, "~w", [Text]),
    close(S).

:- begin_tests(relnav_tilde_data).

test(open_classes_in_order_of_first_appearance) :-
    D = plt_open,
    tilde_new_data(D, []),
    tilde_add_examples(D, [e([p(1)], b), e([p(2)], a), e([], b)], Ids),
    assertion(Ids == [1, 2, 3]),
    tilde_classes(D, Cs),
    assertion(Cs == [b, a]),
    tilde_examples(D, Rows),
    assertion(Rows == [ex(1, 1, 1), ex(2, 2, 2), ex(3, 1, 3)]).

test(examples_as_text_in_batches) :-
    D = plt_text,
    tilde_new_data(D, []),
    tilde_add_examples_text(D, "[e([p(1), q('A b')], b, n1), e([p(2)], a, n2)]", N1),
    tilde_add_examples_text(D, "[e([], b, n3)]", N2),
    assertion(N1-N2 == 2-1),
    tilde_examples(D, Rows),
    assertion(Rows == [ex(1, 1, n1), ex(2, 2, n2), ex(3, 1, n3)]),
    tilde_example_facts(D, [1], [Fs]),
    assertion(Fs == [p(1), q('A b')]).

test(order_classes_renumbers) :-
    D = plt_order,
    tilde_new_data(D, []),
    tilde_add_examples(D, [e([p(1)], b), e([p(2)], a), e([], b)], _),
    tilde_order_classes(D, [c, a, b]),
    tilde_classes(D, Cs),
    assertion(Cs == [c, a, b]),
    tilde_examples(D, Rows),
    assertion(Rows == [ex(1, 3, 1), ex(2, 2, 2), ex(3, 3, 3)]),
    catch(tilde_add_examples(D, [e([], z)], _), E, true),
    assertion(E = error(domain_error(class_in([c, a, b]), z), _)).

test(order_classes_needs_every_label, error(domain_error(class_in([a]), b))) :-
    D = plt_order2,
    tilde_new_data(D, []),
    tilde_add_examples(D, [e([], b), e([], a)], _),
    tilde_order_classes(D, [a]).

test(fixed_classes_reject_others, error(domain_error(class_in([a]), z))) :-
    tilde_new_data(plt_fixed, [a]),
    tilde_add_examples(plt_fixed, [e([], z)], _).

test(background_threads_the_example) :-
    D = plt_thread,
    tilde_new_data(D, [y, n]),
    tilde_add_examples(D, [e([w(g)], y), e([], n)], _),
    tilde_add_background(D, [(h('$VAR'('X')) :- w('$VAR'('X'))), c(1)]),
    tilde_keyed(D, K), msort(K, KS),
    assertion(KS == [h/1, w/1]),
    tilde_stored(D, 1, h(V), S),
    assertion(S == h(1, V)),
    assertion(D:h(1, g)), assertion(\+ D:h(2, _)), assertion(D:c(1)).

test(background_threads_nested_closures) :-
    D = plt_nested,
    tilde_new_data(D, [y, n]),
    tilde_add_examples(D, [e([w(p, a), w(p, b)], y), e([w(p, a)], n)], _),
    tilde_add_background(D, [(h('$VAR'('C'), '$VAR'('Ls')) :- maplist(maplist(w('$VAR'('C'))), '$VAR'('Ls'))),
                             (g('$VAR'('C'), '$VAR'('Ls')) :- include(maplist(w('$VAR'('C'))), '$VAR'('Ls'), '$VAR'('Ls')))]),
    tilde_keyed(D, K), msort(K, KS),
    assertion(KS == [g/2, h/2, w/2]),
    assertion(D:h(1, p, [[a], [b]])), assertion(\+ D:h(2, p, [[a], [b]])),
    assertion(D:h(2, p, [[a]])),
    assertion(D:g(1, p, [[a, b]])), assertion(\+ D:g(2, p, [[a, b]])).

:- end_tests(relnav_tilde_data).

:- begin_tests(relnav_ace_read).

test(settings_with_mode_operators) :-
    tmp_text("rmode(worn(+-X)).\nrmode(atm(+A, #[c, n])).\n", F),
    tilde_read_settings(F, Ts),
    Ts = [t(T1, 1, X1), t(T2, 2, _)],
    assertion(T1 == rmode(worn(+-('$VAR'('X'))))),
    assertion(X1 == "rmode(worn(+-X))"),
    assertion(T2 = rmode(atm(+('$VAR'('A')), #([c, n])))).

test(settings_directive_rejected, throws(relnav_error(unsafe, _, 1, _, _))) :-
    tmp_text(":- halt.\n", F),
    tilde_read_settings(F, _).

test(key_layout_target_in_background) :-
    D = plt_keys,
    tilde_new_data(D, []),
    tmp_text("score(k1, 3).\nscore(k2, -1).\ncolour(k3, red).\nscore(k4, 2).\n", KB),
    tilde_load_kb(KB, D, target(t, 2, 1, 2), info(keys, 4, _)),
    tmp_text("t(K, pos) :- score(K, S), S > 0.\nt(K, neg) :- score(K, S), S =< 0.\nscore(z9, 1).\n", BG),
    tilde_load_bg(BG, D),
    tilde_resolve_targets(D, resolved(N, Skipped, _)),
    assertion(N-Skipped == 3-1),
    tilde_classes(D, Cs), assertion(Cs == [pos, neg]),
    tilde_examples(D, Rows),
    assertion(Rows == [ex(1, 1, k1), ex(2, 2, k2), ex(3, 1, k4)]),
    tilde_example_facts(D, [3], [Fs]),
    assertion(Fs == [score(k4, 2)]).

test(key_layout_target_undefined, throws(relnav_error(input, _, _, _, _))) :-
    D = plt_keys2,
    tilde_new_data(D, []),
    tmp_text("score(k1, 3).\n", KB),
    tilde_load_kb(KB, D, target(t, 2, 1, 2), _),
    tilde_resolve_targets(D, _).

:- end_tests(relnav_ace_read).

:- begin_tests(relnav_coverage).

test(pack_equals_per_candidate_with_errors) :-
    D = plt_err,
    tilde_new_data(D, [p, n]),
    tilde_add_examples(D, [e([v(a), v(5)], p), e([v(5), v(a)], p), e([v(1)], n), e([], n)], _),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    Cands = [[v('$VAR'(1)), '$VAR'(1) > 3], [v('$VAR'(1))], [v('$VAR'(1)), '$VAR'(1) > 0]],
    tilde_score(D, 1, [], Cands, C1),
    tilde_score_per_candidate(D, 1, [], Cands, C2),
    assertion(C1 == C2),
    % example 1 meets the error (a > 3) before its solution 5 > 3: not covered
    assertion(C1 == [[1, 0], [2, 1], [1, 1]]).

test(pack_forest) :-
    mach(D),
    tilde_set_node(D, 1, [1, 2, 3, 4]),
    F = [p(worn('$VAR'(1)), [1], [p(not_replaceable('$VAR'(1)), [2], [])])],
    tilde_score_pack(D, 1, [], F, 2, Cs),
    assertion(Cs == [[1, 2, 0], [0, 2, 0]]).

:- end_tests(relnav_coverage).

:- begin_tests(relnav_clause_text).

test(load_program_with_dynamic_declarations) :-
    tmp_text(":- dynamic tri/2.\nt(A, pos) :- tri(A, _), !.\nt(_, neg).\n", F),
    M = plt_prog,
    tilde_load_program(F, M),
    assertion(M:t(k, neg)),
    assertz(M:tri(k, o1)),
    assertion(M:t(k, pos)).

test(load_program_other_directive, throws(relnav_error(unsafe, _, 1, _, _))) :-
    tmp_text(":- shell(ls).\nt(_, neg).\n", F),
    tilde_load_program(F, plt_prog2).

:- end_tests(relnav_clause_text).
