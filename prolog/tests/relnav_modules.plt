% plunit test over every module of prolog/: no module calls a predicate of
% another relnav module that the other does not export (a module may name its
% own predicates qualified, e.g. for a signal handler) (M:G with M one of
% relnav's modules and G not in M's export list; a closure M:G passed to a
% meta-predicate such as maplist/N may take up to 7 more arguments).
% Run: cd prolog/tests && swipl -g run_tests -t halt relnav_modules.plt

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

module_files(Files) :-
    source_file(module_files(_), Here),
    file_directory_name(Here, TestDir),
    file_directory_name(TestDir, Dir),
    directory_files(Dir, Fs),
    findall(F, ( member(F0, Fs), file_name_extension(_, pl, F0),
                 directory_file_path(Dir, F0, F) ), Files0),
    sort(Files0, Files).

private_calls(Calls) :-
    module_files(Files),
    maplist([F]>>use_module(F), Files),
    findall(M, ( member(F, Files), module_property(M, file(F)) ), Ms),
    findall(Call, ( member(F, Files), file_private_call(F, Ms, Call) ), Calls).

file_private_call(F, Ms, File:Line:(M:N/A)) :-
    file_base_name(F, File),
    setup_call_cleanup(open(F, read, S),
                       findall(Line-T, stream_term(S, Line, T), Terms),
                       close(S)),
    (   module_property(Own, file(F)) -> true ; Own = none ),
    member(Line-T, Terms),
    sub_term(X, T), nonvar(X), X = M:G, atom(M), M \== Own, memberchk(M, Ms), callable(G),
    functor(G, N, A),
    module_property(M, exports(E)),
    \+ ( between(0, 7, K), A1 is A + K, memberchk(N/A1, E) ).

stream_term(S, Line, T) :-
    repeat,
    read_term(S, T0, [term_position(P)]),
    (   T0 == end_of_file
    ->  !, fail
    ;   stream_position_data(line_count, P, Line),
        T = T0
    ).

:- begin_tests(relnav_modules).

test(no_private_calls) :-
    private_calls(Calls),
    assertion(Calls == []).

test(the_check_finds_a_private_call) :-
    % relnav_tilde_data keeps its examples in the unexported example/4
    private_calls(_),
    tmp_file_stream(text, F, S),
    format(S, "p(X) :- relnav_tilde_data:example(X, _, _, _).~n", []),
    format(S, "q(L) :- maplist(relnav_tilde_data:tilde_stored(d, k), L, _).~n", []),
    close(S),
    findall(M, ( module_property(M, file(MF)), module_files(Fs), memberchk(MF, Fs) ), Ms),
    findall(C, file_private_call(F, Ms, C), Calls),
    assertion(Calls = [_:1:(relnav_tilde_data:example/4)]).

:- end_tests(relnav_modules).
