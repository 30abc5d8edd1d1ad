:- module(relnav_world,
          [ add_world/5,                % +Module, +Labels, +Doors, +Floors, +Extra
            add_world_tsv/3             % +Module, +File, +Extra
          ]).
/** <module> World modules: a building's facts, built from compact lists

A world module holds, for every place P with label L: `L(P)`, `place(P)`,
`label(P, L)`; for every door A-B: `con(A, B)` and `con(B, A)`; for every
P-F in Floors: `floor(P, F)`; and the facts of Extra as given.
*/

:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(library(readutil)).

%!  add_world(+Module, +Labels:list, +Doors:list, +Floors:list, +Extra:list) is det.
%
%   Add a world's facts to Module (see module documentation).  Labels is a
%   list of Place-Label, Doors of A-B, Floors of Place-Floor.

add_world(Module, Labels, Doors, Floors, Extra) :-
    must_be(list, Labels), must_be(list, Doors), must_be(list, Floors),
    relnav_bridge:data_module(Module),
    maplist(relnav_bridge:own_predicate(Module), [place/1, label/2, con/2, floor/2]),
    forall(member(P-L, Labels),
           ( must_be(atom, L),
             relnav_bridge:own_predicate(Module, L/1),
             F =.. [L, P],
             assertz(Module:F),
             assertz(Module:place(P)),
             assertz(Module:label(P, L)) )),
    forall(member(A-B, Doors),
           ( assertz(Module:con(A, B)), assertz(Module:con(B, A)) )),
    forall(member(P-Fl, Floors), assertz(Module:floor(P, Fl))),
    relnav_bridge:add_module_facts(Module, Extra).

%!  add_world_tsv(+Module, +File, +Extra:list) is det.
%
%   As add_world/5, with Labels, Doors and Floors read from File, a UTF-8
%   text of tab-separated lines `l Place Label`, `d A B` and `f Place Floor`
%   (Floor an integer).  In a field, `\\`, `\t`, `\n` and `\0` stand for a
%   backslash, a tab, a newline and a NUL character.  This is the bulk path for large
%   buildings: reading it costs a fraction of parsing the same lists as terms.

add_world_tsv(Module, File, Extra) :-
    read_file_to_string(File, Text, [encoding(utf8)]),
    split_string(Text, "\t\n", "", Fields),
    tsv_lists(Fields, Labels, Doors, Floors),
    add_world(Module, Labels, Doors, Floors, Extra).

% Every line has three fields, so the fields of the whole text come in triples.
tsv_lists([], [], [], []) :- !.
tsv_lists([""], [], [], []) :- !.
tsv_lists([T, X, Y|Fs], Ls, Ds, Ps) :-
    tsv_row(T, X, Y, Ls, Ds, Ps, Ls1, Ds1, Ps1), !,
    tsv_lists(Fs, Ls1, Ds1, Ps1).
tsv_lists(Fs, _, _, _) :-
    (   Fs = [T, X, Y|_] -> atomic_list_concat([T, X, Y], '\t', Line) ; atomic_list_concat(Fs, '\t', Line) ),
    domain_error(world_tsv_line, Line).

tsv_row("l", P, L, [PA-LA|Ls], Ds, Fs, Ls, Ds, Fs) :-
    tsv_atom(P, PA), tsv_atom(L, LA).
tsv_row("d", A, B, Ls, [AA-BA|Ds], Fs, Ls, Ds, Fs) :-
    tsv_atom(A, AA), tsv_atom(B, BA).
tsv_row("f", P, F, Ls, Ds, [PA-FN|Fs], Ls, Ds, Fs) :-
    number_string(FN, F), integer(FN),
    tsv_atom(P, PA).

tsv_atom(S, A) :-
    (   sub_string(S, _, _, _, "\\")
    ->  string_codes(S, Cs), unescape(Cs, Us), atom_codes(A, Us)
    ;   atom_string(A, S)
    ).

unescape([], []).
unescape([0'\\, C|Cs], [U|Us]) :- !,
    (   C == 0't -> U = 0'\t
    ;   C == 0'n -> U = 0'\n
    ;   C == 0'0 -> U = 0
    ;   U = C
    ),
    unescape(Cs, Us).
unescape([C|Cs], [C|Us]) :- unescape(Cs, Us).
