:- use_module('../relnav_bridge').
:- use_module('../relnav_read').
:- use_module(library(varnumbers)).

% The windowed reader reads exactly what one plain read_term/3 pass reads,
% whatever falls on a window boundary.

plain_terms(Text, Terms) :-
    setup_call_cleanup(open_string(Text, S), plain_(S, Terms), close(S)).
plain_(S, Terms) :-
    read_term(S, T, [module(relnav_read)]),
    (   T == end_of_file -> Terms = [] ; Terms = [T|Ts], plain_(S, Ts) ).

windowed_terms(Text, Terms) :-
    read_data_text(Text, t, [facts_only(false), check_bodies(false), text(false)], Ts),
    findall(T, ( member(t(T0, _, _), Ts), varnumbers_names(T0, T, _) ), Terms).

% Clauses of every shape that could be cut badly: multi-line, comments with
% brackets and full stops, quoted atoms and strings with ". " and newlines,
% character codes, numbers with a dot.
piece(I, Text) :-
    K is I mod 9,
    piece_(K, I, Text).
piece_(0, I, T) :- format(string(T), "p(~w).~n", [I]).
piece_(1, I, T) :- format(string(T), "q(~w,~n   'a. b(~w',~n   \"s. [ ~w\").~n", [I, I, I]).
piece_(2, I, T) :- format(string(T), "% comment ( [ { . ~w~nr(~w, 0'., 0'(, 1.5e3).~n", [I, I]).
piece_(3, I, T) :- format(string(T), "/* block ( [ {~n. ~w */ s(~w).~n", [I, I]).
piece_(4, I, T) :- format(string(T), "t(~w) :- u(X), v(X, [a, b|_]).~n", [I]).
piece_(5, I, T) :- format(string(T), "w('multi~nline ~w').~n", [I]).
piece_(6, I, T) :- format(string(T), "x(~w, f(g(h(i(j(k)))))). y(~w).~n", [I, I]).
piece_(7, I, T) :- format(string(T), "z(~w, '~w', \"\\\"q\").~n~n~n", [I, I]).
piece_(8, I, T) :-
    length(Cs, 2500), maplist(=(0'x), Cs), atom_codes(Long, Cs),
    format(string(T), "long(~w, '~w',~n ~w).~n", [I, Long, I]).

text(N, Text) :-
    numlist(1, N, Is),
    maplist(piece, Is, Pieces),
    atomics_to_string(Pieces, Text).

:- begin_tests(relnav_read_windows).

test(same_terms_as_one_pass) :-
    text(400, Text),
    string_length(Text, Len), assertion(Len > 20000),
    plain_terms(Text, Plain),
    windowed_terms(Text, Windowed),
    length(Plain, N), length(Windowed, N),
    (   Plain =@= Windowed -> true ; first_difference(Plain, Windowed) ).

first_difference([A|As], [B|Bs]) :-
    (   A =@= B -> first_difference(As, Bs)
    ;   format(user_error, "differ: ~q~n   and: ~q~n", [A, B]), fail
    ).

test(lines_are_absolute) :-
    text(400, Text0),
    string_concat(Text0, "bad(", Text),
    catch(read_data_text(Text, t, [facts_only(false), check_bodies(false)], _),
          relnav_error(syntax, t, Line, _, _), true),
    split_string(Text0, "\n", "", Lines), length(Lines, NL),
    assertion(Line == NL).

% `end_of_file.` ends a Prolog file, as consult/1 reads it: what follows it
% (notes, anything) is not read, wherever a window boundary falls.
test(end_of_file_clause_ends_the_file) :-
    windowed_terms("a.\nend_of_file.\nnotes: ((( not Prolog\n", Ts),
    assertion(Ts == [a]),
    windowed_terms("a.\n'end_of_file'.\n", Ts2),
    assertion(Ts2 == [a]),
    forall(between(1, 9, K),
           ( N is K*37, text(N, Text0),
             atomics_to_string([Text0, "end_of_file.\n", "bad( (( ", Text0], Text),
             plain_terms(Text0, Plain),
             windowed_terms(Text, Windowed),
             assertion(Plain =@= Windowed) )).

test(end_of_file_as_an_argument_is_data) :-
    windowed_terms("a(end_of_file).\nb.\n", Ts),
    assertion(Ts == [a(end_of_file), b]).

test(default_bounds) :-
    findall(N-D, read_limit(N, D), Ls),
    assertion(Ls == [max_depth-1000, max_size-1000000, max_integer_digits-1000]).

test(deep_term_rejected, [throws(relnav_error(input, t, 1, _, _))]) :-
    length(Os, 20000), maplist(=("f("), Os),
    length(Cs, 20000), maplist(=(")"), Cs),
    atomics_to_string(["p("|Os], A), atomics_to_string(Cs, B),
    atomics_to_string([A, "x", B, ").\n"], Text),
    read_data_text(Text, t, [], _).

test(depth_counts_levels) :-
    read_data_text("p(f(f(x))).\n", t, [max_depth(3)], [t(T, 1, _)]),
    assertion(T == p(f(f(x)))),
    catch(read_data_text("p(f(f(x))).\n", t, [max_depth(2)], _), relnav_error(input, t, 1, Msg, _), true),
    assertion(sub_string(Msg, _, _, _, "deeper than 2")).

test(lists_are_one_level) :-
    numlist(1, 5000, L), format(string(Text), "p(~w).~n", [L]),
    read_data_text(Text, t, [max_depth(2)], [t(p(L1), 1, _)]),
    assertion(L1 == L).

test(sleep_rejected, [throws(relnav_error(unsafe, t, 1, _, _))]) :-
    read_data_text("p :- sleep(1).\n", t, [facts_only(false)], _).

:- end_tests(relnav_read_windows).

% Declarations of ordinary Prolog programs (option declarations(true)):
% read and returned, never run; apply's meta-predicates with safe closures.
:- begin_tests(relnav_read_declarations).

decl_error(Text, Kind, Msg) :-
    catch(( read_data_text(Text, t, [facts_only(false), declarations(true)], _), Kind = none, Msg = "" ),
          relnav_error(Kind, t, 1, Msg, _), true).

test(declarations_returned) :-
    read_data_text(":- dynamic p/1.\n:- use_module(library(lists), [append/3]).\nq.\n", t,
                   [declarations(true)], Ts),
    findall(T, member(t(T, _, _), Ts), Terms),
    assertion(Terms == [(:- dynamic(p/1)), (:- use_module(library(lists), [append/3])), q]),
    assertion(\+ current_predicate(relnav_read:p/1)),
    assertion(\+ current_predicate(user:p/1)).

test(builtin_not_declarable) :-
    decl_error(":- dynamic format/2.\n", K, M),
    assertion(K == unsafe),
    assertion(sub_string(M, _, _, _, "format/2 is a built-in or reserved predicate")).

test(import_list_checked) :-
    decl_error(":- use_module(library(lists), [shell/1]).\n", K, M),
    assertion(K == unsafe),
    assertion(sub_string(M, _, _, _, "shell/1 is not exported by library(lists)")).

test(data_libraries_from_relnav_data_lib) :-
    findall(L, relnav_read:data_library(L, _), Ls),
    assertion(Ls == [aggregate, apply, lists, ordsets, pairs]).

test(control_constructs_cannot_be_declared) :-
    forall(member(T, [":- dynamic '|'/2.\n", ":- discontiguous ('^')/2.\n", ":- dynamic {}/1.\n"]),
           ( decl_error(T, K, M),
             assertion(K == unsafe),
             assertion(sub_string(M, _, _, _, "reserved predicate")) )),
    assertion(declared_foreign(world_predicate, '|', 2)),
    assertion(declared_foreign(background, '{}', 1)).

% Why '|'/2 is reserved: it is no predicate, yet the compiler runs (A | B) as (A ; B).
test(bar_is_run_as_disjunction) :-
    M = relnav_read_test_bar,
    set_module(M:base(system)), set_prolog_flag(M:unknown, fail),
    assertion(\+ predicate_property(system:'|'(_, _), defined)),
    assertz(M:(p(X) :- '|'(X = ran, true))),
    assertion(M:p(ran)),
    assertion(relnav_read:control_functor('|', 2)),
    safe_body('|'(shell(x), true), ['|'/2], O),
    assertion(O == shell(x)).

test(apply_closure_checked) :-
    safe_body((maplist(p, L), include(atom, L, _), foldl(q, L, 0, _)), [p/1, q/3], O1),
    assertion(O1 == none),
    safe_body(maplist(shell, _), [], O2), assertion(O2 = shell(_)),
    safe_body(maplist(G, _), [], O3), assertion(O3 = maplist(G, _)),
    safe_body(maplist(p, _), [], O4), assertion(O4 = p(_)),
    safe_body(maplist('$VAR'('G'), _), [], O5), assertion(O5 = maplist('$VAR'('G'), _)),
    safe_body(maplist(maplist('$VAR'('G')), [a]), [], O6), assertion(O6 == maplist(maplist('$VAR'('G')), [a])),
    safe_body(maplist(maplist(shell), [a]), [], O7), assertion(O7 = shell(_)),
    safe_body(foldl(maplist(maplist('$VAR'('G'))), [a], 0, _), [], O8),
    assertion(O8 = foldl(maplist(maplist('$VAR'('G'))), [a], 0, _)).

% A closure M:F with extra arguments X... is the goal ':'(M, F, X...), which
% call/N runs as M:F(X...): apply_closure/3 gives no call for it, so the
% meta-call itself is the offender, whatever the allowed list names.
test(qualified_closures_give_no_call) :-
    forall(member(G, [call(system:shell, x), maplist(system:shell, [x]), call(@(shell, system), x),
                      call(:(system), shell(x)), once(system:shell(x)), call('$VAR'('M'):shell, x),
                      foldl(system:shell, [x], 0, _), include(lists:member(a), [x], _),
                      call(:, system, shell(x)), maplist(@(shell), [x], [system])]),
           ( apply_closure(G, _, Call), assertion(Call == none) )),
    forall(member(G-Al, [call(system:shell, x)-[(:)/3], maplist(system:shell, [x])-[(:)/3],
                         foldl(system:shell, [x], 0, _)-[(:)/5], call(call(system:shell), x)-[(:)/3],
                         call(call, system:shell, x)-[(:)/3, call/2]]),
           ( safe_body(G, Al, O), assertion(O == G) )).

test(qualification_and_meta_calls_are_reserved) :-
    forall(member(N/A, [(:)/1, (:)/2, (:)/3, (:)/7, (@)/1, (@)/3, call/1, call/8, call/9, call/12]),
           ( assertion(relnav_read:reserved_functor(N, A)),
             functor(H, N, A),
             assertion(relnav_read:forbidden_head(H)),
             assertion(declared_foreign(world_predicate, N, A)),
             assertion(declared_foreign(background, N, A)),
             assertion(\+ relnav_read:world_lookup(H, [])) )),
    assertion(\+ relnav_read:reserved_functor(calls, 2)),
    assertion(relnav_read:world_lookup(calls(a, b), [])),
    forall(member(T, [":- dynamic (:)/3.\n", ":- discontiguous (@)/3.\n", ":- dynamic call/9.\n"]),
           ( decl_error(T, K, M),
             assertion(K == unsafe),
             assertion(sub_string(M, _, _, _, "reserved predicate")) )),
    catch(read_data_text("':'(system, shell, x).\n", f, [], _), relnav_error(K2, _, 1, M2, _), true),
    assertion(K2 == unsafe),
    assertion(sub_string(M2, _, _, _, "is reserved")).

% Why call/9 is reserved: it is no built-in, yet a clause defining it would
% take calls of it, and call/9 is what call(G, A1, ..., A8) is read as.
test(call9_is_no_built_in_yet_reserved) :-
    functor(G, call, 9),
    assertion(\+ predicate_property(system:G, built_in)),
    safe_body(call(format, "~@", [shell(x)], a, b, c, d, e, f), [call/9], O),
    assertion(O \== none).

:- end_tests(relnav_read_declarations).

:- begin_tests(relnav_read_messages).

test(bounded_format_keeps_directives) :-
    relnav_read:bounded_format("~q|~w|~D|~a|~*c|~W|~~|~q", [f('A b'), g('A b'), 12345, x, 2, 0'z, h(1), [], 'Q q'], T),
    assertion(T == "f('A b')|g(A b)|12,345|x|zz|h(1)|~|'Q q'").

test(bounded_format_bounds_deep_terms) :-
    length(L, 990), foldl([_, T0, f(T0)]>>true, L, x, Deep),
    relnav_read:bounded_format("calls ~q, which", [Deep], T),
    string_length(T, N),
    assertion(N < 100),
    assertion(sub_string(T, _, _, _, "...")),
    assertion(sub_string(T, _, _, 0, ", which")).

test(term_text_names_variables) :-
    relnav_read:term_text(p('$VAR'('Xs'), _, "s"), true, 12, T),
    assertion(T == "p(Xs,_,\"s\")").

test(random_family_is_library_random) :-
    use_module(library(random), []),
    module_property(random, exports(Es)),
    forall(member(N/A, Es), assertion(relnav_read:random_predicate(N, A))),
    assertion(relnav_read:random_goal(set_random(seed(1)))),
    assertion(relnav_read:random_goal(_ is 1 + random(3))),
    assertion(\+ relnav_read:random_goal(_ is 1 + 2)),
    assertion(\+ relnav_read:random_goal(_ = random(3))).

test(random_goal_refused_with_reason, throws(relnav_error(unsafe, t, 1, _, _))) :-
    read_data_text("p(X) :- X is random(3).\n", t, [facts_only(false)], _).

:- end_tests(relnav_read_messages).
