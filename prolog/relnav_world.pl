:- module(relnav_world,
          [ add_world/5,                % +Module, +Labels, +Doors, +Floors, +Extra
            add_world_tsv/3,            % +Module, +File, +Extra
            add_world_tsv/4,            % +Module, +File, +Extra, +Options
            remove_world/1,             % +Module
            read_world_file/3,          % +File, +Spec, -World
            read_world_file/4,          % +File, +Spec, +Options, -World
            field_escape/2,             % +Value, -Field
            field_unescape/2            % +Field, -Atom
          ]).
/** <module> World modules: a building's facts, built from compact lists

A world module holds, for every place P with label L: `L(P)`, `place(P)`,
`label(P, L)`; for every door A-B: `con(A, B)` and `con(B, A)`; for every
P-F in Floors: `floor(P, F)`; and the facts of Extra as given.
*/

:- use_module(library(error)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(option)).
:- use_module(relnav_read, [read_data_fold/5, data_error/4]).

%!  add_world(+Module, +Labels:list, +Doors:list, +Floors:list, +Extra:list) is det.
%
%   Add a world's facts to Module (see module documentation).  Labels is a
%   list of Place-Label, Doors of A-B, Floors of Place-Floor.

add_world(Module, Labels, Doors, Floors, Extra) :-
    must_be(list, Labels), must_be(list, Doors), must_be(list, Floors),
    world_module(Module),
    add_world_facts(Module, Labels, Doors, Floors),
    relnav_bridge:add_module_facts(Module, Extra).

world_module(Module) :-
    relnav_bridge:data_module(Module),
    maplist(relnav_bridge:own_predicate(Module), [place/1, label/2, con/2, floor/2]).

add_world_facts(Module, Labels, Doors, Floors) :-
    pairs_values(Labels, Ls0),
    sort(Ls0, Ls),
    forall(member(L, Ls),
           ( must_be(atom, L),
             relnav_bridge:own_predicate(Module, L/1) )),
    forall(member(P-L, Labels),
           ( F =.. [L, P],
             assertz(Module:F),
             assertz(Module:place(P)),
             assertz(Module:label(P, L)) )),
    forall(member(A-B, Doors),
           ( assertz(Module:con(A, B)), assertz(Module:con(B, A)) )),
    forall(member(P-Fl, Floors), assertz(Module:floor(P, Fl))).

%!  add_world_tsv(+Module, +File, +Extra:list) is det.
%
%   As add_world/5, with Labels, Doors and Floors read from File, a UTF-8
%   text of blocks.  A block is a header line `l K`, `d K` or `f K` and two
%   lines of K tab-separated fields each: for `l` the places and their
%   labels, for `d` the two ends of the doors, for `f` the places and their
%   floors (integers); a newline ends the last field of a line.  In a field,
%   `\\`, `\t`, `\n`, `\r` and `\0` stand for a backslash, a tab, a
%   newline, a carriage return and a NUL character.  The facts come in the
%   order of the blocks and of the fields in them.  This is the bulk path for
%   large buildings: each line is split into atoms in one call, which costs a
%   fraction of parsing the same lists as terms, and a block's facts are
%   added before the next block is read, so that what is live at once stays
%   small (some thousand records).

add_world_tsv(Module, File, Extra) :-
    add_world_tsv(Module, File, Extra, []).

%!  add_world_tsv(+Module, +File, +Extra:list, +Options) is det.
%
%   As add_world_tsv/3.  Options: escaped(Bool): whether fields may hold
%   escapes (default: looked for in each block); escaped(false) when the
%   writer knows none does.

add_world_tsv(Module, File, Extra, Options) :-
    option(escaped(Esc0), Options, check),
    world_module(Module),
    setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                       tsv_blocks(In, Esc0, Module),
                       close(In)),
    relnav_bridge:add_module_facts(Module, Extra).

tsv_blocks(In, Esc0, Module) :-
    read_line_to_string(In, Header),
    (   Header == end_of_file
    ->  true
    ;   (   split_string(Header, " ", "", [T, KS]),
            number_string(K, KS), integer(K), K >= 0,
            memberchk(T, ["l", "d", "f"])
        ->  true
        ;   domain_error(world_tsv_block, Header)
        ),
        read_line_to_string(In, L1),
        read_line_to_string(In, L2),
        (   Esc0 \== check
        ->  Esc = Esc0
        ;   ( sub_string(L1, _, _, _, "\\") ; sub_string(L2, _, _, _, "\\") )
        ->  Esc = true
        ;   Esc = false
        ),
        tsv_fields(L1, K, Header, Xs0),
        tsv_fields(L2, K, Header, Ys0),
        tsv_atoms(Esc, Xs0, Xs),
        tsv_block(T, Esc, Module, Xs, Ys0),
        tsv_blocks(In, Esc0, Module)
    ).

tsv_fields(Line, K, Header, Fs) :-
    (   K =:= 0, Line == ""
    ->  Fs = []
    ;   string(Line), atomic_list_concat(Fs, '\t', Line), length(Fs, K)
    ->  true
    ;   domain_error(world_tsv_block, Header)
    ).

tsv_block("l", Esc, Module, Ps, Ls0) :-
    tsv_atoms(Esc, Ls0, Ls),
    sort(Ls, Distinct),
    forall(member(L, Distinct),
           ( must_be(atom, L),
             relnav_bridge:own_predicate(Module, L/1) )),
    maplist(add_label(Module), Ps, Ls).
tsv_block("d", Esc, Module, As, Bs0) :-
    tsv_atoms(Esc, Bs0, Bs),
    maplist(add_door(Module), As, Bs).
tsv_block("f", _, Module, Ps, Fs) :-
    maplist(add_floor(Module), Ps, Fs).

add_label(Module, P, L) :-
    F =.. [L, P],
    assertz(Module:F),
    assertz(Module:place(P)),
    assertz(Module:label(P, L)).

add_door(Module, A, B) :-
    assertz(Module:con(A, B)),
    assertz(Module:con(B, A)).

add_floor(Module, P, F) :-
    (   atom_number(F, FN), integer(FN)
    ->  assertz(Module:floor(P, FN))
    ;   domain_error(world_tsv_floor, F)
    ).

%!  remove_world(+Module) is det.
%
%   Remove every predicate of the world module Module (its facts and the
%   clauses installed in it) and the bridge's records of it.  Abolishing a
%   predicate costs a fraction of retracting its clauses one by one (a world
%   of 10^6 places has about 6x10^6 clauses).

remove_world(Module) :-
    must_be(atom, Module),
    forall(( current_predicate(Module:N/A),
             functor(H, N, A),
             \+ predicate_property(Module:H, imported_from(_)) ),
           abolish(Module:N/A)),
    relnav_bridge:clear_module_facts(Module),
    relnav_bridge:forget_module(Module).

tsv_atoms(false, As, As) :- !.
tsv_atoms(true, Fs, As) :- maplist(tsv_atom(true), Fs, As).

tsv_atom(false, A, A) :- !.
tsv_atom(true, F, A) :-
    field_unescape(F, A).

%!  field_escape(+Value, -Field) is det.
%
%   The one escape of the tab-separated fields relnav's files hold (the
%   world blocks of add_world_tsv/4, the columns of read_world_file/4, the
%   tuples of relnav_rmdp's token files; Python's relnav.loading.escape_field
%   is the same): in an atom, a backslash, a tab, a newline, a carriage
%   return and a NUL are written `\\`, `\t`, `\n`, `\r` and `\0`, so that a
%   field holds no tab and a line no line terminator (read_line_to_string/2
%   drops a trailing carriage return).  Any other value is its own field.

field_escape(V, F) :-
    (   atom(V),
        atom_codes(V, Cs),
        member(C, Cs), escaped_code(C, _), !
    ->  foldl(escape_code, Cs, Es, []),
        atom_codes(F, Es)
    ;   F = V
    ).

escape_code(C, [0'\\, E|T], T) :- escaped_code(C, E), !.
escape_code(C, [C|T], T).

escaped_code(0'\\, 0'\\).
escaped_code(0'\t, 0't).
escaped_code(0'\n, 0'n).
escaped_code(0'\r, 0'r).
escaped_code(0, 0'0).

%!  field_unescape(+Field, -Atom) is det.
%
%   The atom whose field_escape/2 is the text Field (an atom or a string);
%   a backslash before any other character stands for that character.

field_unescape(F, A) :-
    (   sub_string(F, _, _, _, "\\")
    ->  string_codes(F, Cs), unescape(Cs, Us), atom_codes(A, Us)
    ;   atom_string(A, F)
    ).

unescape([], []).
unescape([0'\\, C|Cs], [U|Us]) :- !,
    (   escaped_code(U0, C) -> U = U0 ; U = C ),
    unescape(Cs, Us).
unescape([C|Cs], [C|Us]) :- unescape(Cs, Us).


%!  read_world_file(+File, +Spec, -World) is det.
%
%   Read the world file File with the safe reader and check it against Spec,
%   the world vocabulary `spec(Labels, Facts, Single, FloorBound, Vocabulary)`
%   (Python's relnav.world.WORLD_FACTS: Facts a list of `Name-Kinds`; Single
%   the names stated at most once; Vocabulary its text for messages).  The
%   checks, each an error naming file, line and term:
%
%     - every fact is in the vocabulary and its arguments have their kinds:
%       `place` an atom, `floor` an integer within FloorBound, `number` a
%       finite number, `label` one of Labels, `probability` a number in
%       (0, 1], `name` an atom;
%     - a place has one label (a label fact may be repeated); every place
%       named by another fact is declared by a label fact; a door joins two
%       different places; at most one pos/3 and one rect/5 per place;
%     - the facts of Single appear at most once;
%     - the world declares at least one place.
%
%   World is `world(Name, Goal, Start, Prob, Cols, Counts)` with `some(Value)`,
%   or `none` for what the file does not state, and Cols a list Key-Text of tab-joined columns
%   (places, labels, door_a, door_b, floor_p, floor_f, pos_p, pos_x, pos_y,
%   rect_p, rect_x0, rect_y0, rect_x1, rect_y1) and Key-Count of their
%   lengths (counts): an atom holding a tab shows as a count mismatch, and
%   the caller then asks again with the option escape(true) of
%   read_world_file/4, which writes a tab in an atom as `\t` and a backslash
%   as `\\`.  Floats are written as write/1 writes them (they read
%   back exactly).

read_world_file(File, Spec, World) :-
    read_world_file(File, Spec, [], World).

%!  read_world_file(+File, +Spec, +Options, -World) is det.
%
%   As read_world_file/3; Options: escape(Bool) (default false).

read_world_file(File, Spec, Options, World) :-
    Spec = spec(Labels, Facts0, Single, FloorBound, Vocab),
    must_be(list, Labels), must_be(list, Facts0), must_be(list, Single),
    must_be(nonneg, FloorBound),
    maplist(fact_role(Labels, Single), Facts0, Facts),
    W = w(Labels, Facts, FloorBound, Vocab, File),
    read_data_fold(File, [text(false)], world_fact(W), acc([], [], [], [], [], [], []), Acc),
    Acc = acc(Ls, Ds, Fs, Ps, Rs, Once0, Refs0),      % newest first
    (   Ls == []
    ->  throw(relnav_error(input, File, 0,
                           "the world declares no place (declare places with label facts such as ro(r1))", ""))
    ;   true
    ),
    places(File, Ls, Places),
    declared(File, Refs0, Places),
    once_per_place(File, pos/3, Ps),
    once_per_place(File, rect/5, Rs),
    reverse(Once0, Once),
    single(Once, world, none, Name),
    single(Once, goal_label, none, Goal),
    single(Once, start, none, Start),
    single(Once, success_probability, none, Prob),
    option(escape(Esc), Options, false),
    pairs_keys_values(Places, PNames, PLabels),
    doors_columns(Ds, DA, DB),
    floors_columns(Fs, FP, FF),
    geometry_columns(Ps, PP, [PX, PY]),
    geometry_columns(Rs, RP, [RX0, RY0, RX1, RY1]),
    Cols0 = [places-PNames, labels-PLabels, door_a-DA, door_b-DB, floor_p-FP, floor_f-FF,
             pos_p-PP, pos_x-PX, pos_y-PY, rect_p-RP, rect_x0-RX0, rect_y0-RY0,
             rect_x1-RX1, rect_y1-RY1],
    maplist(column(Esc), Cols0, Cols, Counts),
    World = world(Name, Goal, Start, Prob, Cols, Counts).

% fact_role(+Labels, +Single, +Name-Kinds, -(Name/Arity-f(Kinds, Role)))
fact_role(Labels, Single, N-Kinds, N/A-f(Kinds, Role)) :-
    length(Kinds, A),
    (   memberchk(N, Labels) -> Role = label
    ;   memberchk(N, [con, floor, pos, rect]) -> Role = N
    ;   memberchk(N, Single) -> Role = single
    ;   domain_error(world_fact, N)
    ).

% world_fact(+W, +t(Term, Line, _), +Acc0, -Acc)
world_fact(W, t(T, Line, _), Acc0, Acc) :-
    W = w(Labels, Facts, FloorBound, Vocab, File),
    functor(T, N, A),
    (   memberchk(N/A-f(Kinds, Role), Facts)
    ->  true
    ;   data_error(File, Line, "~w/~w is not part of the world vocabulary (allowed: ~w)"-[N, A, Vocab], T)
    ),
    world_args(Kinds, 1, T, Values, File, Line, Labels, FloorBound),
    Acc0 = acc(Ls, Ds, Fs, Ps, Rs, Once, Refs),
    role_fact(Role, N, Values, Line, T, File, Ls, Ds, Fs, Ps, Rs, Once, Refs, Acc).

role_fact(label, N, [P], Line, _, _, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc([P-l(N, Line)|Ls], Ds, Fs, Ps, Rs, Once, Refs)).
role_fact(con, _, [P, Q], Line, T, File, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc(Ls, [D|Ds], Fs, Ps, Rs, Once, [P-Line, Q-Line|Refs])) :-
    (   P == Q
    ->  data_error(File, Line, "con(~q, ~q) connects a place to itself"-[P, Q], T)
    ;   P @< Q
    ->  D = P-Q
    ;   D = Q-P
    ).
role_fact(floor, _, [P, F], Line, _, _, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc(Ls, Ds, [P-F|Fs], Ps, Rs, Once, [P-Line|Refs])).
role_fact(pos, _, [P|XY], Line, _, _, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc(Ls, Ds, Fs, [P-g(XY, Line)|Ps], Rs, Once, [P-Line|Refs])).
role_fact(rect, _, [P|XY], Line, _, _, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc(Ls, Ds, Fs, Ps, [P-g(XY, Line)|Rs], Once, [P-Line|Refs])).
role_fact(single, N, [V], Line, T, File, Ls, Ds, Fs, Ps, Rs, Once, Refs,
          acc(Ls, Ds, Fs, Ps, Rs, [o(N, V, Line)|Once], Refs1)) :-
    (   memberchk(o(N, _, Line0), Once)
    ->  data_error(File, Line, "second ~w/1 fact (the first is on line ~w); a world states it once"-[N, Line0], T)
    ;   true
    ),
    (   N == start -> Refs1 = [V-Line|Refs] ; Refs1 = Refs ).

world_args([], _, _, [], _, _, _, _).
world_args([K|Ks], I, T, [V|Vs], File, Line, Labels, FloorBound) :-
    arg(I, T, X),
    world_arg(File, Line, T, Labels, FloorBound, K, X, V),
    I1 is I + 1,
    world_args(Ks, I1, T, Vs, File, Line, Labels, FloorBound).

world_arg(File, Line, T, Labels, FloorBound, Kind, X, V) :-
    (   arg_kind(Kind, X, Labels, FloorBound, V)
    ->  true
    ;   kind_hint(Kind, X, Labels, FloorBound, What),
        (   var(X) -> Shown = '_' ; Shown = X ),
        data_error(File, Line, "~W is not ~w"-[Shown, [quoted(true), max_depth(6), numbervars(true)], What], T)
    ).

arg_kind(place, X, _, _, X) :- atom(X).
arg_kind(name, X, _, _, X) :- atom(X).
arg_kind(label, X, Labels, _, X) :- atom(X), memberchk(X, Labels).
arg_kind(floor, X, _, Bound, X) :- integer(X), X >= -Bound, X =< Bound.
arg_kind(number, X, _, _, V) :- finite_float(X, V).
arg_kind(probability, X, _, _, V) :- finite_float(X, V), V > 0.0, V =< 1.0.

finite_float(X, V) :-
    (   float(X)
    ->  X =:= X,                        % not NaN
        abs(X) =< 1.0e308,              % nor infinite
        V = X
    ;   integer(X),
        abs(X) < 10^308,
        V is float(X)
    ).

% kind_hint(+Kind, +Arg, +Labels, +FloorBound, -Text): what Arg should have been.
kind_hint(place, X, _, _, Text) :- !,
    (   atomic(X), \+ atom(X)                  % a number or a string
    ->  format(string(Text), "a place name (an atom: write '~w' for a place named ~w)", [X, X])
    ;   Text = "a place name (an atom such as r1 or 'Room 3')"
    ).
kind_hint(Kind, _, Labels, FloorBound, Text) :-
    kind_text(Kind, Labels, FloorBound, Text).

kind_text(name, _, _, "a name (an atom)").
kind_text(label, Labels, _, Text) :-
    atomic_list_concat(Labels, ', ', L),
    format(string(Text), "a label (one of ~w)", [L]).
kind_text(floor, _, Bound, Text) :-
    format(string(Text), "a floor (an integer from -~D to ~D)", [Bound, Bound]).
kind_text(number, _, _, "a finite number").
kind_text(probability, _, _, "a probability (a number p with 0 < p =< 1)").

% places(+File, +Labelled, -Places): Labelled is Place-l(Label, Line) in file
% order; Places the sorted Place-Label pairs.  A place with two labels is an error.
places(File, Ls, Places) :-
    msort(Ls, Sorted),
    places_(Sorted, File, Places).

places_([], _, []).
places_([P-l(L, Line)|T], File, [P-L|Ps]) :-
    skip_same(T, P, L, Line, File, T1),
    places_(T1, File, Ps).

skip_same([P-l(L2, Line2)|T], P, L, Line, File, T1) :- !,
    (   L2 == L
    ->  skip_same(T, P, L, Line, File, T1)
    ;   Term =.. [L2, P],
        data_error(File, Line2, "place ~q has two labels: ~w (line ~w) and ~w"-[P, L, Line, L2], Term)
    ).
skip_same(T, _, _, _, _, T).

% declared(+File, +Refs, +Places): every place in Refs (Place-Line, newest
% first) carries a label.  The first undeclared one in file order is reported.
declared(File, Refs0, Places) :-
    pairs_keys(Places, Declared),               % sorted: Places is
    pairs_keys(Refs0, Named0),
    sort(Named0, Named),
    ord_subtract(Named, Declared, Missing),
    (   Missing == []
    ->  true
    ;   reverse(Refs0, Refs),
        member(P-Line, Refs),
        ord_memberchk(P, Missing), !,
        fact_at(File, Line, names_place(P), T),
        functor(T, N, A),
        data_error(File, Line, "~w/~w names undeclared place ~q (declare it with a label fact such as ro(~q))"-[N, A, P, P], T)
    ).

% fact_at(+File, +Line, :Test, -Fact): the first fact on Line for which call(Test, Fact)
% holds, read again (only to report it; a line may hold several facts).
fact_at(File, Line, Test, T) :-
    catch(read_data_fold(File, [text(false)], fact_on(Line, Test), none, Found), _, Found = none),
    (   Found = some(T) -> true ; T = '?' ).

fact_on(Line, Test, t(T, Line, _), none, some(T)) :- call(Test, T), !.
fact_on(_, _, _, A, A).

names_place(P, T) :- compound(T), T =.. [_|As], member(A, As), A == P, !.

place_fact(N/A, P, T) :- functor(T, N, A), arg(1, T, X), X == P.

once_per_place(File, NA, Gs) :-
    msort(Gs, Sorted),
    once_per_place_(Sorted, NA, File).

once_per_place_([], _, _).
once_per_place_([P-g(_, L1)|T], N, File) :-
    (   T = [P-g(_, L2)|_]
    ->  fact_at(File, L2, place_fact(N, P), T2),
        data_error(File, L2, "second ~w fact for place ~q (the first is on line ~w)"-[N, P, L1], T2)
    ;   once_per_place_(T, N, File)
    ).

single(Once, N, Default, V) :-
    (   memberchk(o(N, V0, _), Once) -> V = some(V0) ; V = Default ).

doors_columns(Ds0, As, Bs) :- sort(Ds0, Ds), pairs_keys_values(Ds, As, Bs).

floors_columns(Fs0, Ps, Fls) :- sort(Fs0, Fs), pairs_keys_values(Fs, Ps, Fls).

geometry_columns([], [], Cols) :-
    maplist(=([]), Cols).
geometry_columns([P-g(XY, _)|Gs], [P|Ps], Cols) :-
    heads_tails(XY, Cols, Tails),
    geometry_columns(Gs, Ps, Tails).

heads_tails([], [], []).
heads_tails([X|Xs], [[X|T]|Cs], [T|Ts]) :-
    heads_tails(Xs, Cs, Ts).

% column(+Escape, +Key-Values, -Key-Text, -Key-Count)
column(Esc, K-Vs, K-Text, K-N) :-
    length(Vs, N),
    (   Esc == true
    ->  maplist(field_escape, Vs, Fs)
    ;   Fs = Vs
    ),
    atomic_list_concat(Fs, '\t', Text).

