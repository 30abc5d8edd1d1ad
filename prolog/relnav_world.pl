:- module(relnav_world,
          [ add_world/5                 % +Module, +Labels, +Doors, +Floors, +Extra
          ]).
/** <module> World modules: a building's facts, built from compact lists

A world module holds, for every place P with label L: `L(P)`, `place(P)`,
`label(P, L)`; for every door A-B: `con(A, B)` and `con(B, A)`; for every
P-F in Floors: `floor(P, F)`; and the facts of Extra as given.
*/

:- use_module(library(error)).
:- use_module(library(apply)).

%!  add_world(+Module, +Labels:list, +Doors:list, +Floors:list, +Extra:list) is det.
%
%   Add a world's facts to Module (see module documentation).  Labels is a
%   list of Place-Label, Doors of A-B, Floors of Place-Floor.

add_world(Module, Labels, Doors, Floors, Extra) :-
    must_be(list, Labels), must_be(list, Doors), must_be(list, Floors),
    relnav_bridge:data_module(Module),
    findall(F, label_fact(Labels, F), LF),
    findall(F, door_fact(Doors, F), DF),
    findall(floor(P, Fl), member(P-Fl, Floors), FF),
    append([LF, DF, FF, Extra], All),
    relnav_bridge:add_module_facts(Module, All).

label_fact(Labels, F) :-
    member(P-L, Labels),
    must_be(atom, L),
    (   F =.. [L, P] ; F = place(P) ; F = label(P, L) ).

door_fact(Doors, F) :-
    member(A-B, Doors),
    (   F = con(A, B) ; F = con(B, A) ).
