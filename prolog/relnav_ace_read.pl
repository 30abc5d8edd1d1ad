:- module(relnav_ace_read,
          [ tilde_read_settings/2,      % +File, -Terms
            tilde_load_kb/4,            % +File, +Data, +Target, -Info
            tilde_load_kb/5,            % +File, +Data, +Target, +Settings, -Info
            tilde_load_bg/2,            % +File, +Data
            tilde_load_bg/3,            % +File, +Data, -Terms
            tilde_resolve_targets/2     % +Data, -Info
          ]).
/** <module> Reading ACE's files: settings (.s), knowledge bases (.kb), background (.bg)

The files are data, read by relnav_read (directives rejected, errors
naming file and line); their examples and background go into a data set of
relnav_tilde_data.

Knowledge bases come in ACE's two layouts:

  - models: `begin(model(K)). ... end(model(K)).`, the class a bare atom
    of classes/1 inside (or a fact of the predict/1 target);
  - keys: every fact has the example key as its first argument.  The class
    is the target fact's class argument; when the knowledge base has no
    target facts, every key that is the first argument of a fact is an
    example, and its class is the first answer of the target over that
    key's facts and the background (tilde_resolve_targets/2, after the
    background is loaded).

Errors about input files are thrown as relnav_error/5 (see relnav_read).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(assoc)).
:- use_module(library(varnumbers)).
:- use_module(relnav_read, [read_data_file/3, data_error/4, spec_pi/2, clause_text/3]).
:- use_module(relnav_tilde_data).

:- op(200, fy, +-).                 % ACE mode symbols, local to this module
:- op(200, fy, -+).
:- op(200, fy, #).

:- dynamic
    pending_target/3.               % pending_target(Data, Target, KbFile)

%!  tilde_read_settings(+File, -Terms) is det.
%
%   Read an ACE settings file as data (facts only, directives rejected with
%   file and line) with ACE's mode operators `+-`, `-+` and `#` (prefix,
%   local to this module), so that `rmode(worn(+-X))` and
%   `rmode(atom(+A, #[c, n]))` can be read.  Terms as read_data_file/3.

tilde_read_settings(File, Terms) :-
    read_data_file(File, [facts_only(true), module(relnav_ace_read)], Terms).

%!  tilde_load_kb(+File, +Data, +Target, -Info) is det.
%
%   Load the examples of an ACE knowledge base File into Data (made by
%   tilde_new_data/2); the layout is detected.  Target is `none` or
%   `target(Name, Arity, KeyPos, ClassPos)` (from predict/1).
%   Info = info(Layout, NExamples, NFacts).  In the key layout without
%   target facts the examples' classes stay open until
%   tilde_resolve_targets/2.

tilde_load_kb(File, Data, Target, Info) :-
    tilde_load_kb(File, Data, Target, none, Info).

%!  tilde_load_kb(+File, +Data, +Target, +Settings, -Info) is det.
%
%   As tilde_load_kb/4.  Settings is `none` or `settings(Path, ClassesLine)`,
%   the settings file the classes and the target came from and the line of
%   its classes/1 (0 if it has none): an error raised because the knowledge
%   base disagrees with them names that file too, appending to the message
%   "; classes/1 is at Path:ClassesLine" (a class outside classes/1, when
%   the settings have one) or "; the settings are Path" (a missing class or
%   target declaration).

tilde_load_kb(File, Data, Target, Settings, Info) :-
    catch(load_kb(File, Data, Target, Info),
          relnav_ace_settings(About, Error),
          settings_context(Settings, About, Error)).

%   settings_error(+About, +File, +Line, +Fmt-Args, +Term): throw data_error/4's
%   error, marked as one about the settings' classes/1 (About = classes) or
%   their declarations (About = settings), for tilde_load_kb/5 to complete.
settings_error(About, File, Line, FA, Term) :-
    catch(data_error(File, Line, FA, Term), E, throw(relnav_ace_settings(About, E))).

settings_throw(About, Error) :-
    throw(relnav_ace_settings(About, Error)).

settings_context(Settings, About, relnav_error(Kind, File, Line, Msg0, Term)) :-
    (   Settings = settings(S, CL)
    ->  (   About == classes, integer(CL), CL > 0
        ->  format(string(Msg), "~w; classes/1 is at ~w:~w", [Msg0, S, CL])
        ;   format(string(Msg), "~w; the settings are ~w", [Msg0, S])
        )
    ;   Msg = Msg0
    ),
    throw(relnav_error(Kind, File, Line, Msg, Term)).

load_kb(File, Data, Target, info(Layout, N, NF)) :-
    read_data_file(File, [facts_only(true), text(false)], Terms0),
    maplist(unbind, Terms0, Terms),
    (   Terms == []
    ->  end_line(File, EL),
        throw(relnav_error(input, File, EL, "the knowledge base contains no examples (no facts at all, up to the end of the file)", ""))
    ;   true
    ),
    (   memberchk(t(begin(model(_)), _, _), Terms)
    ->  Layout = models,
        tilde_classes(Data, Cs),
        (   Cs == [], Target == none
        ->  first_clause(Terms0, L1, X1),
            settings_throw(settings, relnav_error(input, File, L1, "models layout: the settings declare neither classes/1 (the class is a bare atom of it in each model) nor a predict/1 target", X1))
        ;   true
        ),
        models(Terms, File, Data, Target, none, Exs, Outside)
    ;   Layout = keys,
        keys_examples(Terms0, Terms, File, Data, Target, Exs),
        Outside = []
    ),
    (   Exs == []
    ->  end_line(File, EL),
        throw(relnav_error(input, File, EL, "the knowledge base contains no examples (up to the end of the file)", ""))
    ;   true
    ),
    tilde_store_examples(Data, Exs, _),
    forall(member(F, Outside), tilde_store_shared_fact(Data, F)),
    aggregate_all(sum(L), (member(e(_, Fs, _), Exs), length(Fs, L)), NF0),
    length(Outside, NO),
    NF is NF0 + NO,
    length(Exs, N).

%   end_line(+File, -Line): the number of the file's last line (at least 1),
%   the place named by errors about something missing from the whole file.
end_line(File, Line) :-
    read_file_to_string(File, Text, [encoding(utf8)]),
    split_string(Text, "\n", "", Parts),
    length(Parts, N0),
    (   sub_string(Text, _, 1, 0, "\n") -> N1 is N0 - 1 ; N1 = N0 ),
    Line is max(1, N1).

%   first_clause(+Terms, -Line, -Text): the line and text of the first clause
%   read (with text(false)), which errors about the whole file show.
first_clause([t(T, Line, _)|_], Line, Text) :-
    clause_text(T, [], Text).

%   unbind(+T0, -T): the clause read with its '$VAR'(Name) variables made
%   variables again.  A fact of atomic arguments, the bulk of a knowledge
%   base, is its own answer.
unbind(t(T0, L, X), t(T, L, X)) :-
    (   atomic_fact(T0)
    ->  T = T0
    ;   varnumbers_names(T0, T1, _),
        varnumbers(T1, 0, T)
    ).

atomic_fact(T) :- atom(T), !.
atomic_fact(T) :-
    compound(T),
    compound_name_arity(T, N, A),
    N \== '$VAR',
    atomic_args(A, T).

atomic_args(0, _) :- !.
atomic_args(I, T) :-
    arg(I, T, X),
    atomic(X),
    I1 is I - 1,
    atomic_args(I1, T).

%   models(+Terms, +File, +Data, +Target, +Open, -Examples, -Outside)
%   Open is none or open(Key, Line, Facts, Class).
models([], File, _, _, Open, [], []) :- !,
    (   Open = open(K, Line, _, _)
    ->  format(string(Msg), "unterminated model: begin(model(~q)) has no end(model(~q))", [K, K]),
        throw(relnav_error(input, File, Line, Msg, ""))
    ;   true
    ).
models([t(T, Line, Text)|Ts], File, Data, Target, Open, Exs, Out) :-
    (   T = begin(model(K))
    ->  (   Open = open(K0, L0, _, _)
        ->  data_error(File, Line, "begin(model(~q)) inside model ~q (begun at line ~w, not ended)"-[K, K0, L0], T)
        ;   models(Ts, File, Data, Target, open(K, Line, [], none), Exs, Out)
        )
    ;   T = end(model(K))
    ->  (   Open = open(K0, L0, Fs, Class)
        ->  (   K0 == K
            ->  true
            ;   data_error(File, Line, "end(model(~q)) closes model ~q"-[K, K0], T)
            ),
            (   Class == none
            ->  settings_error(settings, File, L0, "model ~q has no class (a bare atom of classes/1)"-[K], begin(model(K)))
            ;   true
            ),
            reverse(Fs, Facts),
            Exs = [e(K, Facts, Class)|Exs1],
            models(Ts, File, Data, Target, none, Exs1, Out)
        ;   data_error(File, Line, "end(model(~q)) without begin(model(~q))"-[K, K], T)
        )
    ;   Open = open(K, L0, Fs, Class)
    ->  model_fact(T, Line, Text, File, Data, Target, Fs, Class, Fs1, Class1),
        models(Ts, File, Data, Target, open(K, L0, Fs1, Class1), Exs, Out)
    ;   Out = [T|Out1],
        models(Ts, File, Data, Target, Open, Exs, Out1)
    ).

model_fact(T, Line, _, File, Data, Target, Fs, Class0, Fs1, Class) :-
    atom(T), !,
    tilde_classes(Data, Cs),
    (   memberchk(T, Cs)
    ->  Fs1 = Fs,
        (   Class0 == none
        ->  Class = T
        ;   data_error(File, Line, "second class ~q in one model (already ~q)"-[T, Class0], T)
        )
    ;   Target \== none
    ->  Fs1 = [T|Fs], Class = Class0           % a propositional fact
    ;   settings_error(classes, File, Line, "class ~q is not in classes/1 ~q"-[T, Cs], T)
    ).
model_fact(T, Line, _, File, Data, target(N, A, _, CP), Fs, Class0, Fs, Class) :-
    functor(T, N, A), !,
    arg(CP, T, C),
    check_class(Data, File, Line, C, T),
    (   Class0 == none -> Class = C
    ;   data_error(File, Line, "second class ~q in one model (already ~q)"-[C, Class0], T)
    ).
model_fact(T, _, _, _, _, _, Fs, Class, [T|Fs], Class).

check_class(Data, File, Line, C, T) :-
    (   tilde_class_index(Data, C, _)
    ->  true
    ;   tilde_classes(Data, Cs),
        settings_error(classes, File, Line, "class ~q is not in classes/1 ~q"-[C, Cs], T)
    ).

keys_examples(Terms0, Terms, File, Data, Target, Exs) :-
    (   Target = target(N, A, KP, CP)
    ->  true
    ;   first_clause(Terms0, L1, X1),
        settings_throw(settings, relnav_error(input, File, L1, "the knowledge base contains no examples: no begin(model(_)) in it, and the settings declare no predict/1 target for the key layout", X1))
    ),
    findall(K-(C-Line), ( member(t(T, Line, _), Terms), functor(T, N, A),
                          arg(KP, T, K), arg(CP, T, C) ), Targets),
    (   Targets == []
    ->  key_order(Terms, File, Keys),
        assertz(pending_target(Data, Target, File)),
        findall(K-('$none'-0), member(K, Keys), Pending),
        group_facts(Terms, File, N/A, Keys, Pending, Exs)
    ;   forall(member(_-(C-Line), Targets), check_class(Data, File, Line, C, C)),
        check_unique_keys(Targets, File),
        pairs_keys(Targets, Keys),
        group_facts(Terms, File, N/A, Keys, Targets, Exs)
    ).

%   key_order(+Terms, +File, -Keys): the first arguments of the facts, in
%   order of first appearance (the examples of a key layout without target
%   facts).
key_order(Terms, File, Keys) :-
    foldl(first_key(File), Terms, t-[], _-Rev),
    reverse(Rev, Keys).

first_key(File, t(T, Line, _), S0-Ks0, S-Ks) :-
    (   compound(T)
    ->  arg(1, T, K),
        (   S0 == t -> empty_assoc(A0) ; A0 = S0 ),
        (   get_assoc(K, A0, _)
        ->  S = A0, Ks = Ks0
        ;   put_assoc(K, A0, true, S), Ks = [K|Ks0]
        )
    ;   data_error(File, Line, "fact is missing its example key (an atom, but the key layout needs the key as first argument)"-[], T)
    ).

check_unique_keys(Targets, File) :-
    msort(Targets, Sorted),
    (   append(_, [K-(_-_), K-(_-L2)|_], Sorted)
    ->  data_error(File, L2, "two target facts for example key ~q"-[K], K)
    ;   true
    ).

%   group_facts(+Terms, +File, +N/A, +Keys, +Targets, -Exs): the facts of each
%   key in Targets (Key-(Class-Line), in order), in file order; target facts
%   are left out.  Every other fact's first argument must be a key; the first
%   fact in the file that breaks this is the error.  (keysort/2 is stable:
%   grouping the sorted pairs keeps each key's facts in file order.)
group_facts(Terms, File, NA, Keys, Targets, Exs) :-
    keyed_pairs(Terms, NA, Pairs, Atoms),
    keysort(Pairs, Sorted),
    group_pairs_by_key(Sorted, Groups),
    sort(Keys, SKeys),
    known_groups(SKeys, Groups, Known, Unknown),
    (   Atoms == [], Unknown == []
    ->  true
    ;   first_stray(Atoms, Unknown, File, NA)
    ),
    list_to_assoc(Known, Assoc),
    findall(e(K, Facts, C),
            ( member(K-(C-_), Targets), get_assoc(K, Assoc, Fs), strip_lines(Fs, Facts) ),
            Exs).

%   keyed_pairs(+Terms, +N/A, -Pairs, -Atoms): Key-f(Fact, Line) for every
%   compound fact but the target's; Atoms is Line-Fact for every atom fact.
keyed_pairs([], _, [], []).
keyed_pairs([t(T, Line, _)|Ts], N/A, Pairs, Atoms) :-
    (   functor(T, N, A)
    ->  keyed_pairs(Ts, N/A, Pairs, Atoms)
    ;   compound(T)
    ->  arg(1, T, K),
        Pairs = [K-f(T, Line)|Pairs1],
        keyed_pairs(Ts, N/A, Pairs1, Atoms)
    ;   Atoms = [Line-T|Atoms1],
        keyed_pairs(Ts, N/A, Pairs, Atoms1)
    ).

%   known_groups(+Keys, +Groups, -Known, -Unknown): Known is Key-Facts for
%   every key of the ordered set Keys (Facts [] when it has none), Unknown
%   the facts of the groups whose key is not in Keys.  Both lists are in
%   standard order of keys, as Groups is.
known_groups([], Gs, [], U) :- !,
    foldl(stray_facts, Gs, U, []).
known_groups([K|Ks], [], [K-[]|Known], []) :- !,
    known_groups(Ks, [], Known, []).
known_groups([K|Ks], [G-Fs|Gs], Known, Unknown) :-
    compare(O, K, G),
    (   O == (=)
    ->  Known = [K-Fs|Known1],
        known_groups(Ks, Gs, Known1, Unknown)
    ;   O == (<)
    ->  Known = [K-[]|Known1],
        known_groups(Ks, [G-Fs|Gs], Known1, Unknown)
    ;   foldl(stray_fact, Fs, Unknown, Unknown1),
        known_groups([K|Ks], Gs, Known, Unknown1)
    ).

stray_facts(_-Fs, U0, U) :- foldl(stray_fact, Fs, U0, U).
stray_fact(f(T, Line), [Line-T|U], U).

%   first_stray(+Atoms, +Unknown, +File, +N/A): throw the error of the fact
%   that comes first in the file among the atom facts and the facts whose
%   first argument is no key.
first_stray(Atoms, Unknown, File, N/A) :-
    append(Atoms, Unknown, All),
    keysort(All, [Line-T|_]),
    (   compound(T)
    ->  arg(1, T, K),
        data_error(File, Line, "fact is missing its example key: first argument ~q is not the key of any ~w/~w example"-[K, N, A], T)
    ;   data_error(File, Line, "fact is missing its example key (an atom, but the key layout needs the key as first argument)"-[], T)
    ).

strip_lines([], []).
strip_lines([f(T, _)|Fs], [T|Ts]) :- strip_lines(Fs, Ts).

%!  tilde_load_bg(+File, +Data) is det.
%!  tilde_load_bg(+File, +Data, -Terms) is det.
%
%   Read background File (clauses allowed, bodies may call the file's own
%   predicates, the keyed predicates and safe built-ins) and add it to Data
%   as tilde_add_clauses/2 does.  The declarations of ordinary Prolog
%   programs are accepted and not run (relnav_read's declarations(true)):
%   a predicate declared `dynamic` and given no clauses is defined in Data
%   without clauses, so calling it fails; the other declarations change
%   nothing.  Terms are the file's clauses and declarations as read
%   (variables '$VAR'(Name)), for tilde_add_background/2 and saved programs.

tilde_load_bg(File, Data) :-
    tilde_load_bg(File, Data, _).

tilde_load_bg(File, Data, Terms) :-
    Opts = [facts_only(false), declarations(true)],
    read_data_file(File, [check_bodies(false)|Opts], Terms0),
    findall(N/A, ( member(t(T, _, _), Terms0), T \= (:- _), clause_head(T, H), functor(H, N, A) ), Own),
    findall(PI, ( member(t((:- dynamic(Spec)), _, _), Terms0), spec_pi(Spec, PI) ), Declared),
    tilde_keyed(Data, Keyed),
    append([Own, Declared, Keyed], Allowed),
    read_data_file(File, [allowed(Allowed)|Opts], Terms1),
    findall(T, member(t(T, _, _), Terms1), Terms),
    maplist(unbind, Terms1, Terms2),
    findall(C, ( member(t(C, _, _), Terms2), C \= (:- _) ), Clauses),
    forall(( member(PI, Declared), \+ memberchk(PI, Own), \+ memberchk(PI, Keyed) ),
           relnav_bridge:own_predicate(Data, PI)),
    tilde_add_clauses(Data, Clauses).

clause_head((H :- _), H) :- !.
clause_head(H, H).

%!  tilde_resolve_targets(+Data, -Info) is det.
%
%   For a key-layout data set loaded without target facts: the class of
%   every example is the first answer of the target for its key, over the
%   key's facts and the background.  Examples without an answer are
%   dropped (the rest renumbered 1..N in order).  Info =
%   resolved(NExamples, NSkipped, NFacts); resolved(N, 0, -1) when nothing
%   was pending.  Throws if the background does not define the target.

tilde_resolve_targets(Data, Info) :-
    (   retract(pending_target(Data, target(N, A, KP, CP), File))
    ->  resolve(Data, N, A, KP, CP, File, Info)
    ;   aggregate_all(count, tilde_example(Data, _, _, _), Count),
        Info = resolved(Count, 0, -1)
    ).

resolve(Data, N, A, KP, CP, File, resolved(NK, NS, NF)) :-
    functor(G0, N, A),
    tilde_stored(Data, _, G0, S0),
    (   functor(S0, SN, SA), current_predicate(Data:SN/SA)
    ->  true
    ;   end_line(File, EL),
        format(string(Msg), "the knowledge base contains no examples: no ~w/~w facts (the predict/1 target of the key layout), and the background does not define ~w/~w", [N, A, N, A]),
        throw(relnav_error(input, File, EL, Msg, ""))
    ),
    findall(Id-K, tilde_example(Data, Id, _, K), Rows),
    foldl(resolve_one(Data, N, A, KP, CP, File), Rows, [], Rev),
    reverse(Rev, Kept),
    length(Rows, NAll),
    length(Kept, NK),
    NS is NAll - NK,
    (   NK =:= 0
    ->  end_line(File, EL),
        format(string(Msg), "the knowledge base contains no examples: the target ~w/~w has an answer for none of its ~w keys", [N, A, NAll]),
        throw(relnav_error(input, File, EL, Msg, ""))
    ;   true
    ),
    (   NS =:= 0
    ->  forall(member(Id-_-C, Kept), tilde_set_class(Data, Id, C))
    ;   findall(Id, member(Id-_-_, Kept), Ids),
        tilde_example_facts(Data, Ids, FactLists),
        tilde_wipe_examples(Data),
        findall(e(K, Fs, C), ( nth1(I, Kept, _-K-C), nth1(I, FactLists, Fs) ), Exs),
        tilde_store_examples(Data, Exs, _)
    ),
    findall(Id, member(Id-_-_, Kept), Ids1),
    (   NS =:= 0 -> Ids2 = Ids1 ; numlist(1, NK, Ids2) ),
    tilde_example_facts(Data, Ids2, FLs),
    aggregate_all(sum(L), (member(Fs1, FLs), length(Fs1, L)), NF).

resolve_one(Data, N, A, KP, CP, File, Id-K, Acc0, Acc) :-
    functor(G, N, A),
    arg(KP, G, K),
    arg(CP, G, C),
    tilde_stored(Data, Id, G, S),
    (   relnav_bridge:user_holds(Data:S)
    ->  (   atomic(C)
        ->  Acc = [Id-K-C|Acc0]
        ;   end_line(File, EL),
            format(string(Msg), "the target ~w/~w gives key ~q the class ~q, which is not a constant", [N, A, K, C]),
            throw(relnav_error(input, File, EL, Msg, ""))
        )
    ;   Acc = Acc0
    ).
