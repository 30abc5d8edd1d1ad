:- module(relnav_read,
          [ read_data_file/3,           % +File, +Options, -Terms
            read_data_text/4,           % +Text, +Name, +Options, -Terms
            read_data_fold/5,           % +File, +Options, :Step, +A0, -A
            load_data_file/3,           % +File, +Module, +Options
            safe_body/3,                % +Body, +Allowed, -Offender
            declared_foreign/3,         % +Kind, +Name, +Arity
            spec_pi/2,                  % +Spec, -Name/Arity
            apply_closure/3,            % +Goal, -Closure, -Call
            data_error/4,               % +File, +Line, +Format-Args, +Term
            read_limit/2,               % ?Name, ?Default
            clause_text/3,              % +Term, +Options, -Text
            check_domain_goals/5        % +Text, +File, +Line, +Allowed, +Fluents
          ]).
/** <module> Reading user files as data, never as code

Every file a user hands to relnav (worlds, domains, ACE settings and
knowledge bases, traces, policies, T-R programs) is read here, term by term,
with read_term/3.  Nothing in the file is executed.  Directives (`:- G`, `?- G`)
are rejected, except the declarations options name, which are checked,
returned as terms and never run: `:- dynamic PIs` (options
dynamic_declarations and declarations), `:- discontiguous PIs`, `:-
use_module(library(L))`, `:- use_module(library(L), Imports)` and `:-
ensure_loaded(library(L))` for the libraries data modules already see
(option declarations; Imports must be exports of L), and a policy's leading
`:- module(Name, Exports)` (option policy_module).  A declaration may not
name a built-in or reserved predicate.  Rejected too are clauses that would
change how Prolog reads or runs code (term_expansion/2, goal_expansion/2,
DCG rules, ...) and clause bodies
that call anything but declared predicates and safe built-ins; built-ins that
block or wait (sleep/1, thread_*, wait_for_input/3, reading user_input, ...)
are rejected even where library(sandbox) would accept them, and so is
every use of Prolog's random number generator (library(random),
set_random/1, the arithmetic functions random/1 and random_float/0):
relnav makes every random choice from the seed the user sets, and that
seed does not reach Prolog's generator, so data must be deterministic; for
the same reason the clock, the operating system's entropy and the engine's
global variables are refused (nondeterministic_goal/2).  A data file may
not define or declare a control construct (control_functor/2), such as
`'|'/2`, which Prolog runs as `;/2`, nor `:`/N, `@`/N or call/N of any
arity (reserved_functor/2); a closure in call/N, maplist/N, foldl/N, ...
may not be module-qualified (`M:F`, `@(F, M)`).
Errors are thrown as

    relnav_error(Kind, File, Line, Message, TermText)

which the bridge turns into a Python InputError naming file and line.
Terms in Message and TermText are written with their variables' names and
a bound (term_text/4: in full up to 400 characters, else to a depth of 12
and at most 400 characters), so a clause nested a thousand levels deep
gives a message of a few lines.

Options (lists):

  - facts_only(Bool): reject clauses with a body (default true).
  - allowed(List): Name/Arity indicators a clause body may call besides
    safe built-ins and the safe library predicates data modules see
    (relnav_data_lib), decided by library(sandbox).
  - check_bodies(Bool): check rule bodies (default true); false only for a
    first pass that collects declarations.
  - text(Bool): give each clause's text (default true); false leaves it `""`
    (bulk readers that format a term only when they report it).
  - module(M): read (and write the texts) with the operators of module M
    (default relnav_read), e.g. ACE's mode operators `+-` and `#`.
  - dynamic_declarations(Bool): accept `:- dynamic Name/Arity, ...`
    declarations (returned as terms, not run; default false), as the
    programs of the tree learner carry them for plain Prolog.
  - declarations(Bool): also accept the declarations ordinary Prolog
    programs carry (returned as terms, not run; default false), as ACE's
    background files are plain Prolog: `:- dynamic PIs`, `:- discontiguous
    PIs`, `:- use_module(library(L))` (also with an import list) and `:-
    ensure_loaded(library(L))` for the libraries data modules already see
    (lists, apply, aggregate, pairs, ordsets: nothing is loaded; an import
    list may name only the library's exports).  Any other directive is
    still rejected.
  - policy_module(Bool): the file is a policy and its first term may be
    `:- module(Name, [Name/Arity, ...])` (default false).  That directive is
    checked (each export must be defined in the file) and dropped from the
    terms read; a module directive anywhere else, and every other directive,
    is still rejected.

## Bounds

Every clause is bounded, so that no file can exhaust a stack, crash the
embedded Prolog or make a recursive walk (here, in the bridge's JSON encoding
or in its Python decoding) fail.  The bounds are options with defaults given
by read_limit/2:

  - max_depth(D), default 1,000: nesting depth of a clause's term.  A
    compound is one level deeper than the deepest of its arguments; a proper
    list is one level deeper than its deepest element (its length does not
    count); an atom, number, string or variable has depth 0.  So `p(a)` has
    depth 1, `ro(f(f(x)))` depth 3, and a rule body of N conjuncts depth of
    at least N + 1.
  - max_size(S), default 1,000,000: size of a clause's term in cells, as
    term_size/2 counts them.
  - max_integer_digits(G), default 1,000: digits of an integer.

A clause over a bound is rejected with its file and line.  SWI-Prolog's
parser recurses in C for every open bracket, and the embedded engine cannot
catch a C-stack overflow, so the text is parsed in windows of at most
`window_chars` (2,000) characters ending at a line end; a clause longer
than that is parsed in a thread whose C stack is sized for the number of
brackets in its text, and its term leaves that thread only once it is
within the bounds.

Three more rules keep a term's meaning what it was written as: the term
`'$VAR'(Name)` (which relnav uses for the variables it reads), SWI-Prolog
dicts and compounds without arguments (`f()`) are rejected in data files.
A clause whose head has more arguments than a predicate may have (the flag
`max_procedure_arity`, 1,024) is rejected at its line, before anything tries
to add it.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- autoload(library(sandbox), [safe_goal/1]).   % loaded by the first rule body checked
:- use_module(library(varnumbers)).
:- use_module(relnav_data_lib, []).      % data_library/2 reads its imports

:- meta_predicate read_data_fold(+, +, 3, +, -).

%!  read_limit(?Name, ?Default) is nondet.
%
%   The bounds of a clause (see module documentation) and their defaults:
%   `max_depth` 1,000, `max_size` 1,000,000, `max_integer_digits` 1,000.
%   Python's decoding of read terms (relnav.prolog_text, bridge/engine.py)
%   must handle terms of `max_depth`.

read_limit(max_depth, 1000).
read_limit(max_size, 1000000).
read_limit(max_integer_digits, 1000).

% Characters parsed at once in the calling thread: at most this many open
% brackets, far below the nesting that overflows an 8 MB C stack (about
% 11,000 levels in the embedded engine).
window_chars(2000).

% C stack for the thread that parses a longer clause: per open bracket of its
% text (the parser uses about 700 bytes a level) and a base.
c_stack_per_bracket(2048).
c_stack_base(4 000 000).

%!  read_data_file(+File, +Options, -Terms) is det.
%
%   Terms is a list of t(Term, Line, Text) for the clauses of File, in order.
%   Variables of Term are bound to '$VAR'(Name); Text is the clause as written
%   by writeq/1 with those names (`""` with text(false)).  Throws
%   relnav_error/5 on syntax errors, directives, forbidden clauses and
%   clauses over a bound.

read_data_file(File, Options, Terms) :-
    file_text(File, Text),
    read_source(Text, File, Options, Terms).

%!  read_data_fold(+File, +Options, :Step, +A0, -A) is det.
%
%   Fold Step over the clauses of File as read_data_file/3 reads them:
%   call(Step, t(Term, Line, Text), Acc0, Acc) for each clause in order,
%   without building the list (bulk readers check each clause as it comes).

read_data_fold(File, Options, Step, A0, A) :-
    file_text(File, Text),
    read_fold(Text, File, Options, Step, A0, A).

file_text(File, Text) :-
    must_be(atom, File),
    (   exists_file(File)
    ->  true
    ;   exists_directory(File)
    ->  throw(relnav_error(input, File, 0, "is a directory, not a file", ""))
    ;   throw(relnav_error(input, File, 0, "file does not exist", ""))
    ),
    catch(setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                             read_string(In, _, Text),
                             close(In)),
          error(E, _),
          ( format(string(Msg), "cannot read the file: ~q", [E]),
            throw(relnav_error(input, File, 0, Msg, "")) )).

%!  read_data_text(+Text, +Name, +Options, -Terms) is det.
%
%   As read_data_file/3, reading from the string Text; Name is used in errors.

read_data_text(Text, Name, Options, Terms) :-
    must_be(string, Text),
    read_source(Text, Name, Options, Terms).

read_source(Text, File, Options, Terms) :-
    read_fold(Text, File, Options, collect, Terms, []).

collect(T, [T|Ts], Ts).

%   The file being read is kept in the global variable relnav_reading while it
%   is read (and left there if reading ends in an exception): a limit of the
%   bridge call that is hit meanwhile names the file (relnav_bridge resets it
%   at the start of every call).  If reading fails, the previous value is back.
read_fold(Text, File, Options, Step, A0, A) :-
    (   nb_current(relnav_reading, Prev) -> true ; Prev = none ),
    nb_setval(relnav_reading, File),
    (   read_fold_(Text, File, Options, Step, A0, A)
    ->  nb_setval(relnav_reading, Prev)
    ;   nb_setval(relnav_reading, Prev),
        fail
    ).

read_fold_(Text, File, Options, Step, A0, A) :-
    limits(Options, Lim),
    string_length(Text, N),
    (   option(policy_module(true), Options)
    ->  read_from(Text, N, 0, 1, File, Lim, Options, lead_step(Step, File),
                  lead(0, none, [], A0), lead(_, Dir, Heads, A)),
        check_exports(Dir, Heads, File)
    ;   read_from(Text, N, 0, 1, File, Lim, Options, Step, A0, A)
    ).

% lead_step(+Step, +File, +T, +Lead0, -Lead): with policy_module(true), the
% file's first term may be its `:- module(Name, Exports)` directive (checked
% by check_clause/4).  It is not passed on to Step (relnav loads the clauses
% into its own data module; the name is ignored); a module directive after
% the first term is rejected.  Lead is lead(Count, Directive, Heads, Acc).
lead_step(Step, File, t(T, Line, X), lead(K, D0, H0, A0), lead(K1, D, H, A)) :-
    K1 is K + 1,
    (   T = (:- module(_, _))
    ->  (   K =:= 0
        ->  D = dir(T, Line), H = H0, A = A0
        ;   data_error(unsafe, File, Line, "a module/2 directive is allowed only as the first term of a policy file"-[], T)
        )
    ;   D = D0,
        clause_head(T, Head),
        (   callable(Head) -> functor(Head, HN, HA), H = [HN/HA|H0] ; H = H0 ),
        call(Step, t(T, Line, X), A0, A)
    ).

check_exports(none, _, _).
check_exports(dir((:- module(M, Es)), Line), Heads, File) :-
    forall(member(E, Es),
           (   memberchk(E, Heads)
           ->  true
           ;   data_error(File, Line, "module ~q exports ~q, which the file does not define"-[M, E], (:- module(M, Es)))
           )).

limits(Options, lim(D, S, G, Big)) :-
    read_limit(max_depth, D0), option(max_depth(D), Options, D0),
    read_limit(max_size, S0), option(max_size(S), Options, S0),
    read_limit(max_integer_digits, G0), option(max_integer_digits(G), Options, G0),
    must_be(positive_integer, D), must_be(positive_integer, S), must_be(positive_integer, G),
    Big is 10^G.

% read_from(+Text, +N, +Pos, +Line, +File, +Lim, +Options, -Terms)
%
% Pos is a clause boundary (0-based character offset) on line Line.

read_from(Text, N, Pos, Line, File, Lim, Options, Step, A0, A) :-
    read_from(Text, N, Pos, Line, false, File, Lim, Options, Step, A0, A).

% read_from(+Text, +N, +Pos, +Line, +Skip, +File, +Lim, +Options, +Step, +A0, -A)
%
% Skip: the clause at Pos was folded already (it is read again only to find
% where it ends).

read_from(_, N, Pos, _, _, _, _, _, _, A, A) :- Pos >= N, !.
read_from(Text, N, Pos, Line, Skip, File, Lim, Options, Step, A0, A) :-
    window(Text, N, Pos, End, Final),
    (   End =:= Pos
    ->  Stop = long, A1 = A0
    ;   Len is End - Pos,
        sub_string(Text, Pos, Len, _, W),
        setup_call_cleanup(open_string(W, S),
                           read_window(S, Final, File, Line, Lim, Options, Step, Skip, none,
                                       A0, A1, Stop),
                           close(S))
    ),
    (   Stop == stop
    ->  Pos1 = N, Line1 = Line, Skip1 = false, A2 = A1      % an `end_of_file.` clause ends the file
    ;   Stop = at(Rel, Line1, Skip1)
    ->  Pos1 is Pos + Rel, A2 = A1
    ;   Stop = after_first
    ->  sub_string(Text, Pos, Len, _, W),
        setup_call_cleanup(open_string(W, S2),      % S is the closed first window's stream
                           ( read_module(Options, M),
                             read_term(S2, _, [module(M)]), stream_here(S2, Line, at(Rel, Line1)) ),
                           close(S2)),
        Pos1 is Pos + Rel, Skip1 = false, A2 = A1
    ;   long_clause(Text, N, Pos, Line, File, Lim, Options, Step, A1, A2, Pos1, Line1),
        Skip1 = false
    ),
    read_from(Text, N, Pos1, Line1, Skip1, File, Lim, Options, Step, A2, A).

% window(+Text, +N, +Pos, -End, -Final): the window from Pos ends after the
% last newline within window_chars characters, or at the end of Text.
% End = Pos when there is no such newline.

window(Text, N, Pos, End, Final) :-
    window_chars(L),
    (   N - Pos =< L
    ->  End = N, Final = true
    ;   Final = false,
        sub_string(Text, Pos, L, _, W),
        last_newline(W, L, B),
        End is Pos + B
    ).

% last_newline(+W, +I, -End): End is one past the last newline among the
% first I characters of W; 0 if there is none.  (string_code/3 on W: on a
% long string it is linear in the string's length.)
last_newline(W, I, End) :-
    (   I =< 0
    ->  End = 0
    ;   string_code(I, W, 0'\n)
    ->  End = I
    ;   I1 is I - 1,
        last_newline(W, I1, End)
    ).

% read_window(+S, +Final, +File, +Line0, +Lim, +Options, +Step, +Skip, +Last, +A0, -A, -Stop)
%
% Fold Step over the clauses of the window stream S.  Stop tells where
% reading goes on: at(RelPos, Line, Skip), a clause boundary (the start of
% the last clause read, to be skipped, when the next one did not fit);
% after_first when that would be the window's start again; `long` when the
% first clause does not fit in a non-final window.  Last is last(RelPos,
% Line) of the last clause read, or none.  (Asking the stream for its
% position before every clause would cost a third of reading it.)

read_window(S, Final, File, Line0, Lim, Options, Step, Skip, Last, A0, A, Stop) :-
    read_module(Options, M),
    window_clause(S, Final, File, Line0, M, R),
    (   R = clause(T0, VNs, Line, Rel)
    ->  (   Skip == true
        ->  A1 = A0
        ;   clause_term(T0, VNs, Line, File, Lim, Options, Term),
            call(Step, Term, A0, A1)
        ),
        read_window(S, Final, File, Line0, Lim, Options, Step, false, last(Rel, Line), A1, A, Stop)
    ;   R = eof
    ->  A = A0, stream_here(S, Line0, at(C, L)), Stop = at(C, L, false)
    ;   R = stop
    ->  A = A0, Stop = stop
    ;   A = A0,                                     % incomplete
        (   Last == none
        ->  Stop = long
        ;   Last = last(0, _)
        ->  Stop = after_first
        ;   Last = last(Rel, L)
        ->  Stop = at(Rel, L, true)
        )
    ).

% Position of S as at(CharOffset, AbsoluteLine).
stream_here(S, Line0, at(C, L)) :-
    character_count(S, C),
    line_count(S, L1),
    L is Line0 + L1 - 1.

% read_module(+Options, -M): the module whose operators reading uses.
read_module(Options, M) :-
    option(module(M), Options, relnav_read).

% window_clause(+S, +Final, +File, +Line0, +M, -R): R is clause(Term, VarNames,
% Line, RelPos) with the line and offset where the term starts, eof, stop
% (the clause `end_of_file.`, which ends a Prolog file as in consult/1:
% nothing after it is read), or incomplete (a syntax error in a non-final
% window).
window_clause(S, Final, File, Line0, M, R) :-
    catch(read_term(S, T0, [ variable_names(VNs), term_position(P),
                             syntax_errors(error), module(M) ]),
          error(syntax_error(What), Ctx),
          true),
    (   var(What)
    ->  (   T0 == end_of_file
        ->  (   P = '$stream_position'(Start, _, _, _),
                character_count(S, C),
                C - Start > 1                           % the clause `end_of_file.` was read
            ->  R = stop
            ;   R = eof
            )
        ;   P = '$stream_position'(Rel, L1, _, _),
            Line is Line0 + L1 - 1,
            R = clause(T0, VNs, Line, Rel)
        )
    ;   Final == true
    ->  syntax_failure(File, Line0, What, Ctx)
    ;   R = incomplete
    ).

% A clause that does not fit in a window: parse the text from Pos in a
% thread with a C stack sized for its brackets, in windows that double until
% the clause fits or the text ends.  Terms-Rest holds the clause (or nothing
% when only layout was left).

long_clause(Text, N, Pos, Line, File, Lim, Options, Step, A0, A, Pos1, Line1) :-
    window_chars(L0),
    long_clause(Text, N, Pos, Line, File, Lim, Options, Step, L0, A0, A, Pos1, Line1).

long_clause(Text, N, Pos, Line, File, Lim, Options, Step, L, A0, A, Pos1, Line1) :-
    L2 is 2*L,
    (   N - Pos =< L2
    ->  End = N, Final = true
    ;   Final = false,
        End is Pos + L2
    ),
    Len is End - Pos,
    sub_string(Text, Pos, Len, _, W),
    brackets(W, Brackets),
    Lim = lim(_, MaxSize, _, _),
    (   Brackets > MaxSize
    ->  format(string(Msg), "clause text holds more than ~D brackets (bound max_size ~D)", [MaxSize, MaxSize]),
        throw(relnav_error(input, File, Line, Msg, ""))
    ;   true
    ),
    c_stack_per_bracket(PB), c_stack_base(CB),
    Stack is CB + PB*Brackets,
    thread_self(Me),
    read_module(Options, M),
    setup_call_cleanup(thread_create(long_read(Me, W, Final, File, Line, Lim, M), Id, [c_stack(Stack)]),
                       thread_get_message(Me, long_read(Id, R)),
                       reap(Id)),
    (   R = clause(T0, VNs, Line2, Rel)
    ->  clause_term(T0, VNs, Line2, File, Lim, Options, Term),
        call(Step, Term, A0, A),
        Pos1 is Pos + Rel,
        count_lines(Text, Pos, Pos1, Line, Line1)
    ;   R = incomplete
    ->  long_clause(Text, N, Pos, Line, File, Lim, Options, Step, L2, A0, A, Pos1, Line1)
    ;   R = eof
    ->  A = A0, Pos1 = End, count_lines(Text, Pos, Pos1, Line, Line1)
    ;   R = error(E)
    ->  throw(E)
    ).

% The reading thread is joined however the wait ends (a time limit of the
% caller may interrupt it).
reap(Id) :-
    catch(thread_signal(Id, throw(relnav_read_stop)), _, true),
    catch(thread_join(Id, _), _, true).

long_read(Me, W, Final, File, Line0, Lim, M) :-
    thread_self(Id),
    catch(long_read_(W, Final, File, Line0, Lim, M, R), E, R = error(E)),
    thread_send_message(Me, long_read(Id, R)).

% A clause counts as read only if reading it stopped before the end of a
% non-final window (the window may end inside a token).
long_read_(W, Final, File, Line0, Lim, M, R) :-
    string_length(W, Len),
    setup_call_cleanup(open_string(W, S),
                       ( window_clause(S, Final, File, Line0, M, R0),
                         stream_here(S, Line0, at(Rel, _)) ),
                       close(S)),
    (   R0 = clause(T0, VNs, Line, _)
    ->  (   Final == false, Rel >= Len
        ->  R = incomplete
        ;   check_limits(T0, File, Line, Lim),
            R = clause(T0, VNs, Line, Rel)
        )
    ;   R0 = eof
    ->  (   Final == true -> R = eof ; R = incomplete )
    ;   R = incomplete
    ).

brackets(W, N) :-
    split_string(W, "([{", "", Parts),
    length(Parts, N1),
    N is N1 - 1.

count_lines(Text, From, To, Line0, Line) :-
    Len is To - From,
    sub_string(Text, From, Len, _, S),
    split_string(S, "\n", "", Parts),
    length(Parts, N),
    Line is Line0 + N - 1.

% clause_term(+T0, +VarNames, +Line, +File, +Lim, +Options, -t(Term, Line, Text))

clause_term(T0, VNs, Line, File, Lim, Options, t(T, Line, Text)) :-
    (   var(T0)
    ->  data_error(File, Line, "a variable is not a clause"-[], T0)
    ;   true
    ),
    check_limits(T0, File, Line, Lim),
    (   ground(T0)
    ->  T = T0
    ;   bind_var_names(T0, VNs, T)
    ),
    check_clause(T, File, Line, Options),
    (   memberchk(text(false), Options)
    ->  Text = ""
    ;   clause_text(T, Options, Text)
    ).

%!  clause_text(+Term, +Options, -Text) is det.
%
%   Text is Term (variables bound to '$VAR'(Name)) as read_data_file/3 gives a
%   clause's text: written by writeq/1 with the operators of the reading module
%   (option module(M)).  Readers that use text(false) call it for the clauses
%   they report.

clause_text(T, Options, Text) :-
    read_module(Options, M),
    format(string(Text), '~W', [T, [quoted(true), numbervars(true), spacing(next_argument), module(M)]]).

%   check_limits(+Term, +File, +Line, +Lim) is det.
%
%   Throw unless Term is within the bounds and holds no '$VAR'/1 term and no
%   dict.  A walk in Prolog (no C recursion), before any C-recursive
%   operation (writing, asserting) sees the term.

check_limits(T, _, _, lim(_, MaxS, _, Big)) :-
    flat(T, MaxS, Big), !.
check_limits(T, File, Line, lim(MaxD, MaxS, G, Big)) :-
    term_size(T, Size),
    (   Size > MaxS
    ->  format(string(Msg), "clause is too large: ~D cells (bound max_size ~D)", [Size, MaxS]),
        throw(relnav_error(input, File, Line, Msg, ""))
    ;   true
    ),
    catch(walk(T, 0, MaxD, Big), limit(Why), limit_error(Why, T, File, Line, MaxD, G)).

limit_error(depth, _, File, Line, MaxD, _) :-
    format(string(Msg), "clause is nested deeper than ~D levels (bound max_depth)", [MaxD]),
    throw(relnav_error(input, File, Line, Msg, "")).
limit_error(integer, _, File, Line, _, G) :-
    format(string(Msg), "integer with more than ~D digits (bound max_integer_digits)", [G]),
    throw(relnav_error(input, File, Line, Msg, "")).
limit_error(var_term, T, File, Line, _, _) :-
    data_error(File, Line, "the term '$VAR'/1 is reserved (relnav writes variables with it) and is not allowed in a data file"-[], T).
limit_error(zero_arity(Name), T, File, Line, _, _) :-
    data_error(File, Line, "~q() is a compound without arguments, which is not data (write the atom ~q)"-[Name, Name], T).
limit_error(dict, T, File, Line, _, _) :-
    data_error(File, Line, "dicts are not allowed in a data file"-[], T).

% The common case, checked without a walk: an atom, or a compound of atoms,
% strings, floats and small integers that is not '$VAR'/1 nor a dict.
flat(T, _, _) :- atom(T), !.
flat(T, MaxS, Big) :-
    compound(T),
    compound_name_arity(T, N, A),
    A > 0, A < MaxS,
    N \== '$VAR', N \== '[|]',
    \+ is_dict(T),
    flat_args(A, T, Big).

flat_args(0, _, _) :- !.
flat_args(I, T, Big) :-
    arg(I, T, X),
    (   atom(X) -> true
    ;   float(X) -> true
    ;   integer(X) -> X < Big, X > -Big
    ;   string(X)
    ),
    I1 is I - 1,
    flat_args(I1, T, Big).

walk(T, D, MaxD, Big) :-
    (   compound(T)
    ->  (   D >= MaxD
        ->  throw(limit(depth))
        ;   true
        ),
        D1 is D + 1,
        compound_name_arity(T, Name, Arity),
        (   Name == '[|]', Arity == 2
        ->  walk_list(T, D1, MaxD, Big)
        ;   Name == '$VAR', Arity == 1
        ->  throw(limit(var_term))
        ;   is_dict(T)
        ->  throw(limit(dict))
        ;   Arity == 0
        ->  throw(limit(zero_arity(Name)))
        ;   walk_args(1, Arity, T, D1, MaxD, Big)
        )
    ;   integer(T), ( T >= Big ; T =< -Big )
    ->  throw(limit(integer))
    ;   true
    ).

walk_args(I, A, T, D, MaxD, Big) :-
    (   I > A
    ->  true
    ;   arg(I, T, X),
        walk(X, D, MaxD, Big),
        I1 is I + 1,
        walk_args(I1, A, T, D, MaxD, Big)
    ).

% A proper list is one level; the cells of a partial list each count.
walk_list(L, D, MaxD, Big) :-
    '$skip_list'(Len, L, Tail),
    (   Tail == []
    ->  walk_elems(L, D, MaxD, Big)
    ;   DT is D + Len - 1,
        (   DT >= MaxD -> throw(limit(depth)) ; true ),
        walk_partial(L, D, MaxD, Big)
    ).

walk_elems([], _, _, _).
walk_elems([X|Xs], D, MaxD, Big) :-
    walk(X, D, MaxD, Big),
    walk_elems(Xs, D, MaxD, Big).

walk_partial(L, D, MaxD, Big) :-
    (   compound(L), L = [X|Xs]
    ->  walk(X, D, MaxD, Big),
        D1 is D + 1,
        walk_partial(Xs, D1, MaxD, Big)
    ;   walk(L, D, MaxD, Big)
    ).

syntax_failure(File, Line0, What, Ctx) :-
    (   Ctx = stream(_, L, _, _), integer(L), L > 0 -> Line is Line0 + L - 1
    ;   Ctx = file(_, L, _, _), integer(L), L > 0 -> Line is Line0 + L - 1
    ;   Line = Line0
    ),
    syntax_words(What, Words),
    format(string(Msg), "syntax error: ~w", [Words]),
    throw(relnav_error(syntax, File, Line, Msg, "")).

% syntax_words(+What, -Words): SWI-Prolog's syntax error term in words.
syntax_words(end_of_file, "the file ends inside a clause (is a full stop missing?)") :- !.
syntax_words(end_of_clause_expected, "end of clause expected (is a full stop missing?)") :- !.
syntax_words(end_of_file_in_quoted(Q), Words) :- !,
    format(string(Words), "the file ends inside a quoted text opened by ~w (is a closing ~w missing?)", [Q, Q]).
syntax_words(What, Words) :-
    atom(What), !,
    split_string(What, "_", "", Parts),
    atomic_list_concat(Parts, ' ', Words).
syntax_words(What, What).

bind_var_names(T0, VNs, T) :-
    copy_term(T0-VNs, T-VNs1),
    maplist([N=V]>>(V = '$VAR'(N)), VNs1),
    numbervars(T, 0, _, [singletons(false)]).

%!  check_clause(+Clause, +File, +Line, +Options) is det.
%
%   Throw unless Clause is acceptable data under Options.

check_clause(T, File, Line, _) :-
    var(T), !,
    data_error(File, Line, "a variable is not a clause"-[], T).
check_clause((:- D), File, Line, Options) :-
    option(declarations(true), Options),
    nonvar(D), D \= dynamic(_),
    declaration(D, Kind), !,
    check_declaration(Kind, D, File, Line).
check_clause((:- dynamic(Spec)), File, Line, Options) :-
    (   option(dynamic_declarations(true), Options)
    ->  true
    ;   option(declarations(true), Options)
    ), !,
    check_spec(dynamic, Spec, dynamic(Spec), File, Line).
check_clause((:- module(M, Es)), File, Line, Options) :-
    option(policy_module(true), Options), !,
    check_module_directive(M, Es, File, Line).
check_clause((:- D), File, Line, _) :- !,
    data_error(unsafe, File, Line, "directive rejected (files are data; nothing in them is run)"-[], (:- D)).
check_clause((?- D), File, Line, _) :- !,
    data_error(unsafe, File, Line, "directive rejected (files are data; nothing in them is run)"-[], (?- D)).
check_clause((H --> B), File, Line, _) :- !,
    data_error(unsafe, File, Line, "DCG rule rejected (files are data; write the clauses it stands for)"-[], (H --> B)).
check_clause(T, File, Line, _) :-
    clause_head(T, H),
    callable(H),
    functor(H, N, A),
    A > 1024,
    current_prolog_flag(max_procedure_arity, Max),
    A > Max, !,
    data_error(File, Line, "~q/~w has more arguments than a Prolog predicate may have (~w)"-[N, A, Max], N/A).
check_clause(T, File, Line, _) :-
    clause_head(T, H),
    forbidden_head(H), !,
    functor(H, N, A),
    (   control_functor(N, A)
    ->  data_error(unsafe, File, Line, "~q/~w is a control construct of Prolog (a goal with it runs its arguments as goals) and cannot be defined in a data file"-[N, A], T)
    ;   reserved_functor(N, A)
    ->  data_error(unsafe, File, Line, "~q/~w is reserved (module qualification :/N and @/N and the meta-call call/N run their arguments as goals) and cannot be defined in a data file"-[N, A], T)
    ;   data_error(unsafe, File, Line, "~w/~w changes how Prolog reads or runs code and is not allowed in a data file"-[N, A], T)
    ).
check_clause((H :- B), File, Line, Options) :- !,
    (   option(facts_only(true), Options, true)
    ->  data_error(unsafe, File, Line, "rules are not allowed here, only facts"-[], (H :- B))
    ;   (   callable(H) -> true
        ;   data_error(File, Line, "clause head is not callable"-[], (H :- B))
        ),
        option(allowed(Allowed), Options, []),
        (   option(check_bodies(false), Options)
        ->  true
        ;   safe_body(B, Allowed, Offender)
        ->  (   Offender == none
            ->  true
            ;   offender_error("clause body", Offender, File, Line, (H :- B))
            )
        ;   data_error(unsafe, File, Line, "clause body cannot be checked"-[], (H :- B))
        )
    ).
check_clause(T, File, Line, _) :-
    (   callable(T) -> true
    ;   data_error(File, Line, "not a fact"-[], T)
    ).

% offender_error(+Where, +Offender, +File, +Line, +Clause): throw the error
% for the goal safe_body/3 refused in Clause (Where: "clause body", or the
% domain conjunction it is in).  A variable (as read: '$VAR'(Name)) is named
% as the user wrote it; the extra arguments a closure is called with are
% fresh variables, written `_`.
offender_error(W, O, File, Line, C) :-
    O = '$VAR'(_), !,
    data_error(unsafe, File, Line, "~w calls the variable ~q, which could stand for any goal; call declared predicates and safe built-ins by name"-[W, O], C).
offender_error(W, O, File, Line, C) :-
    inner_closure(O, V), qualified_closure(V), !,
    data_error(unsafe, File, Line, "~w calls ~q with the module-qualified closure ~q, which could reach any module; name the predicate without a module"-[W, O, V], C).
offender_error(W, O, File, Line, C) :-
    var_closure(O, V), !,
    data_error(unsafe, File, Line, "~w calls ~q with the closure ~q, a variable, which could stand for any goal; a closure names a declared predicate or a safe built-in or library predicate"-[W, O, V], C).
offender_error(W, O, File, Line, C) :-
    (   O = aggregate_all(T, _, _), random_template(T)
    ;   callable(O), nondeterministic_goal(O, random)
    ), !,
    data_error(unsafe, File, Line, "~w calls ~q, which uses Prolog's random number generator; relnav's seed does not set it, so the user's seed would not decide what it draws (data must be deterministic: relnav makes every random choice, from the seed the user sets)"-[W, O], C).
offender_error(W, O, File, Line, C) :-
    (   O = aggregate_all(T, _, _), nondeterministic_template(T, Source)
    ;   callable(O), nondeterministic_goal(O, Source)
    ), !,
    source_words(Source, Words),
    data_error(unsafe, File, Line, "~w calls ~q, which reads ~w, so the same seed could give other output on another run (data must be deterministic: relnav makes every random choice, from the seed the user sets)"-[W, O, Words], C).
offender_error(W, O, File, Line, C) :-
    qualified_closure(O), !,
    data_error(unsafe, File, Line, "~w calls ~q, a module-qualified goal, which could reach any module; call the predicate by its name"-[W, O], C).
offender_error(W, O, File, Line, C) :-
    callable(O), functor(O, N, A), reserved_functor(N, A), !,
    data_error(unsafe, File, Line, "~w calls ~q, a control construct whose goals cannot be checked; write the goals it stands for"-[W, O], C).
offender_error(W, O, File, Line, C) :-
    callable(O), functor(O, ON, OA), blocking(ON, OA),
    system_or_library(O), !,
    data_error(unsafe, File, Line, "~w calls ~q, which blocks, waits or changes the engine and is not allowed in data"-[W, O], C).
offender_error(W, O, File, Line, C) :-
    data_error(unsafe, File, Line, "~w calls ~q, which is neither a declared predicate nor a safe built-in or library predicate"-[W, O], C).

source_words(clock, "the clock or the engine's counters").
source_words(os_random, "the operating system's random source").
source_words(engine, "the engine's global state (which relnav's own calls change)").

% var_closure(+Goal, -V): Goal is a call of a library(apply) meta-predicate
% whose closure, or a closure inside it, is the variable V ('$VAR'(Name)).
var_closure(G, V) :-
    inner_closure(G, V),
    nonvar(V), V = '$VAR'(_).

% inner_closure(+Goal, -Closure): Goal is a call of a meta-predicate of
% apply_closure/3 and Closure the innermost closure it reaches (its own, or
% that of the meta-call its closure stands for, ...).
inner_closure(G, V) :-
    apply_closure(G, C, Call),
    (   Call == none
    ->  V = C
    ;   inner_closure(Call, V)
    ).

forbidden_head_pi(N, A) :- functor(H, N, A), forbidden_head(H).

%!  spec_pi(+Spec, -PI) is nondet.
%
%   PI is each Name/Arity of the predicate indicators Spec of a `dynamic`
%   or `discontiguous` declaration (`p/1, q/2` or `[p/1, q/2]`), as read
%   by read_data_file/3.

spec_pi((A, B), PI) :- !, ( spec_pi(A, PI) ; spec_pi(B, PI) ).
spec_pi(L, PI) :- is_list(L), !, member(X, L), spec_pi(X, PI).
spec_pi(PI, PI).

% declaration(+Directive, -Kind): the declarations of ordinary Prolog
% programs that option declarations(true) accepts without running them.
declaration(discontiguous(_), pis).
declaration(use_module(_), library).
declaration(use_module(_, _), library).
declaration(ensure_loaded(_), library).

%!  data_library(?Name, ?Module) is nondet.
%
%   library(Name), module Module, is one of the libraries whose predicates
%   data modules see: those relnav_data_lib imports (lists, apply,
%   aggregate, pairs, ordsets), read off its imports.

data_library(L, M) :-
    setof(L0-M0, data_library_(L0, M0), LMs),
    member(L-M, LMs).

data_library_(L, M) :-
    predicate_property(relnav_data_lib:P, imported_from(M)),
    \+ predicate_property(relnav_data_lib:P, built_in),
    module_property(M, file(F)),
    file_base_name(F, B),
    file_name_extension(L, _, B).

check_declaration(pis, D, File, Line) :-
    arg(1, D, Spec),
    functor(D, N, _),
    check_spec(N, Spec, D, File, Line).
check_declaration(library, D, File, Line) :-
    arg(1, D, Lib),
    (   nonvar(Lib), Lib = library(L), atom(L), data_library(L, M)
    ->  (   D = use_module(_, Imports)
        ->  check_imports(Imports, L, M, D, File, Line)
        ;   true
        )
    ;   findall(X, data_library(X, _), Xs),
        atomic_list_concat(Xs, ', ', Known),
        data_error(unsafe, File, Line, "directive rejected: only the libraries a data file already sees may be named (~w); nothing is loaded"-[Known], (:- D))
    ).

% check_spec(+Kind, +Spec, +Declaration, +File, +Line): Spec are Name/Arity
% indicators of predicates a data file may declare.
check_spec(Kind, Spec, D, File, Line) :-
    (   \+ pi_spec(Spec)
    ->  data_error(File, Line, "a ~w declaration needs Name/Arity indicators"-[Kind], (:- D))
    ;   spec_pi(Spec, N/A), forbidden_head_pi(N, A)
    ->  data_error(unsafe, File, Line, "~q/~w is a built-in or reserved predicate and cannot be declared ~w"-[N, A, Kind], (:- D))
    ;   true
    ).

pi_spec(V) :- var(V), !, fail.
pi_spec((A, B)) :- !, pi_spec(A), pi_spec(B).
pi_spec(L) :- is_list(L), !, L \== [], maplist(pi_spec, L).
pi_spec(N/A) :- atom(N), integer(A), A >= 0.

% check_imports(+Imports, +Library, +Module, +Declaration, +File, +Line):
% the import list of `use_module(library(Library), Imports)` names only
% predicates Module exports, as Name/Arity or Name//Arity.
check_imports(Is, L, M, D, File, Line) :-
    (   is_list(Is), forall(member(I, Is), import_pi(I, _))
    ->  module_property(M, exports(Es)),
        (   member(I, Is), import_pi(I, PI), \+ memberchk(PI, Es)
        ->  data_error(unsafe, File, Line, "~q is not exported by library(~w)"-[I, L], (:- D))
        ;   true
        )
    ;   data_error(File, Line, "the import list of library(~w) must be a list of Name/Arity"-[L], (:- D))
    ).

import_pi(V, _) :- var(V), !, fail.
import_pi(N/A, N/A) :- atom(N), integer(A), A >= 0.
import_pi(N//A0, N/A) :- atom(N), integer(A0), A0 >= 0, A is A0 + 2.

% check_module_directive(+Name, +Exports, +File, +Line): a policy file's
% `:- module(Name, Exports)`: Name an atom, Exports a list of Name/Arity.
check_module_directive(M, Es, File, Line) :-
    (   atom(M)
    ->  true
    ;   data_error(File, Line, "the module name must be an atom"-[], (:- module(M, Es)))
    ),
    (   is_list(Es), forall(member(E, Es), ( nonvar(E), E = N/A, atom(N), integer(A), A >= 0 ))
    ->  true
    ;   data_error(File, Line, "the export list must be a list of Name/Arity"-[], (:- module(M, Es)))
    ).

clause_head((H :- _), H) :- !.
clause_head((H --> _), H) :- !.
clause_head(H, H).

forbidden_head(H) :- var(H), !, fail.
forbidden_head(_:_).
forbidden_head(term_expansion(_, _)).
forbidden_head(term_expansion(_, _, _, _)).
forbidden_head(goal_expansion(_, _)).
forbidden_head(goal_expansion(_, _, _, _)).
forbidden_head((_ --> _)).
forbidden_head(H) :-
    callable(H),
    functor(H, N, A),
    (   reserved_functor(N, A)
    ->  true
    ;   system_head(N, A)
    ).

% system_head(+Name, +Arity): Name/Arity is a built-in.  Answers are kept
% (built-ins do not change), as a world file asks about the same few heads
% hundreds of thousands of times.
:- dynamic known_head/3.
system_head(N, A) :-
    (   known_head(N, A, B)
    ->  B == true
    ;   functor(G, N, A),
        (   predicate_property(system:G, built_in) -> B = true ; B = false ),
        (   predicate_property(known_head(_, _, _), number_of_clauses(C)), C > 10000
        ->  retractall(known_head(_, _, _))
        ;   true
        ),
        assertz(known_head(N, A, B)),
        B == true
    ).

%!  check_domain_goals(+Text, +File, +Line, +Allowed, +Fluents) is det.
%
%   Text is the text of a domain fact read by read_data_file/3: action/4,
%   value_rule/2, absorbing/1 or constraint/1, whose conjunction (a list)
%   relnav matches against states and calls.  Every atom of it that is
%   called (not a fluent of Fluents, not an `X \= Y` constraint) is checked
%   as safe_body/3 checks a rule body, with one more kind of goal accepted
%   at any depth (inside `\+`, `;`, `->`, forall/2, findall/3, once/1, ...):
%   a call of a name that is not declared (Allowed, Name/Arity) and that no
%   built-in or library predicate has, which is looked up in the world
%   (false if the world has no such facts).  A control construct
%   (control_functor/2) is never such a name.  An atom refused throws the
%   error a rule body with that goal gets.  Other terms are left alone.

check_domain_goals(Text, File, Line, Allowed, Fluents) :-
    must_be(string, Text),
    term_string(T0, Text, [variable_names(VNs), module(relnav_read)]),
    bind_var_names(T0, VNs, T),
    (   domain_conjunction(T, What, Conj), is_list(Conj)
    ->  format(string(W), "the ~w", [What]),
        forall(( member(A, Conj), called_atom(A, Fluents) ),
               check_domain_goal(A, Allowed, W, File, Line, T))
    ;   true
    ).

domain_conjunction(action(_, _, B, _), "precondition of action/4", B).
domain_conjunction(value_rule(_, B), "condition of value_rule/2", B).
domain_conjunction(absorbing(B), "condition of absorbing/1", B).
domain_conjunction(constraint(B), "condition of constraint/1", B).

called_atom(A, Fluents) :-
    \+ ( compound(A), A = (_ \= _) ),
    \+ ( callable(A), A \= '$VAR'(_), functor(A, N, Ar), memberchk(N/Ar, Fluents) ).

check_domain_goal(A, Allowed, W, File, Line, T) :-
    (   safe_body(A, Allowed, domain, O)
    ->  (   O == none
        ->  true
        ;   offender_error(W, O, File, Line, T)
        )
    ;   data_error(unsafe, File, Line, "~w cannot be checked"-[W], T)
    ).

% world_lookup(+Goal, +Allowed): in a domain conjunction, Goal calls a name
% nothing defines but the world's facts: not declared, no built-in, no
% library predicate, no reserved name (reserved_functor/2: no control
% construct, no `:`/N or `@`/N, no call/N).
world_lookup(G, Al) :-
    callable(G), G \= '$VAR'(_),
    functor(G, N, A),
    \+ reserved_functor(N, A),
    \+ internal_name(N),
    \+ memberchk(N/A, Al),
    \+ system_or_library(G).

%!  safe_body(+Body, +Allowed, -Offender) is semidet.
%
%   Offender is `none` if every goal of Body is a control construct
%   (`,`, `;`, `|` which Prolog runs as `;`, `->`, `*->`, `\+`, findall/3,
%   forall/2, aggregate_all/3) whose goals are such goals, a call of a
%   predicate in Allowed (Name/Arity; one that names a built-in or a
%   predicate of relnav_data_lib is checked as that predicate, as a name
%   the file does not define resolves to it; a control construct is never
%   such a call), a built-in or library predicate visible in data modules
%   (relnav_data_lib) that library(sandbox) accepts as safe and that gives
%   the same answers on every run (nondeterministic_goal/2) and whose name
%   does not begin with `$` (internal_name/1), or a call of a
%   meta-predicate of apply_closure/3 (library(apply)'s, call/1..8, once/1,
%   ignore/1, not/1) whose closure, with its extra arguments, is such a
%   call; otherwise the first offending goal (the meta-call itself if its
%   closure is a variable or not callable, the outermost meta-call as
%   written when a closure inside a closure is).

safe_body(B, Al, O) :- safe_body(B, Al, body, O).

% safe_body(+Body, +Allowed, +Mode, -Offender): Mode `body` (a rule body) or
% `domain` (a domain conjunction: world_lookup/2 goals are accepted too).
safe_body(B, _, _, Offender) :- var(B), !, Offender = B.
safe_body((A, B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body((A ; B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body('|'(A, B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body((A -> B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body((A *-> B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body(\+ A, Al, M, O) :- !, safe_body(A, Al, M, O).
safe_body(findall(_, G, _), Al, M, O) :- !, safe_body(G, Al, M, O).
safe_body(forall(A, B), Al, M, O) :- !, safe_pair(A, B, Al, M, O).
safe_body(aggregate_all(T, G, R), Al, M, O) :- !,
    (   nondeterministic_template(T, _)
    ->  O = aggregate_all(T, G, R)
    ;   safe_body(G, Al, M, O)
    ).
safe_body(G, Al, _, none) :-
    callable(G),
    functor(G, N, A),
    memberchk(N/A, Al),
    \+ reserved_functor(N, A),
    \+ declared_foreign(world_predicate, N, A), !.
safe_body(G, Al, M, O) :-
    apply_closure(G, C, G1), !,
    (   G1 == none
    ->  (   nonvar(C), C = '$VAR'(_), apply_meta_extra(G, 0)
        ->  O = C                   % call(G), once(G), ...: the variable as written
        ;   O = G
        )
    ;   safe_body(G1, Al, M, O1),
        (   O1 == G1, apply_closure(G1, _, _)
        ->  O = G                   % a closure's closure is a variable: the goal as written
        ;   O = O1
        )
    ).
safe_body(!, _, _, none) :- !.
safe_body(true, _, _, none) :- !.
safe_body(G, Al, domain, none) :-
    world_lookup(G, Al), !.
safe_body(G, _, _, O) :-
    callable(G),
    functor(G, N, A),
    functor(Fresh, N, A),
    (   \+ reserved_functor(N, A),
        \+ internal_name(N),
        \+ nondeterministic_goal(G, _),
        \+ blocking(N, A),
        visible_safe(Fresh)
    ->  O = none
    ;   O = G
    ).

%!  control_functor(?Name, ?Arity) is nondet.
%
%   A goal Name(...) is a control construct of SWI-Prolog: its compiler or
%   call/1 runs it by calling (some of) its arguments, whatever predicates
%   a module defines.  These are the built-in control constructs and
%   meta-calls, and `'|'/2`, which is no predicate but is read from `(A |
%   B)` and run as `(A ; B)`.  `^/2` and `{}/1` count too: bagof/3, setof/3
%   and library(aggregate) run the G of `V^G`, DCG bodies and
%   library(yall) the G of `{G}`.  A data file may not define or declare a
%   control construct, and a call of one is checked by what it calls (or
%   refused), never accepted as a call of a declared or world predicate.

control_functor(',', 2).
control_functor(';', 2).
control_functor('|', 2).
control_functor('->', 2).
control_functor('*->', 2).
control_functor('\\+', 1).
control_functor(':', 2).
control_functor('@', 2).
control_functor('$', 1).
control_functor('^', 2).
control_functor('{}', 1).
control_functor(not, 1).
control_functor(once, 1).
control_functor(ignore, 1).
control_functor('$meta_call', 1).
control_functor(call, 1).
control_functor(call, 2).
control_functor(call, 3).
control_functor(call, 4).
control_functor(call, 5).
control_functor(call, 6).
control_functor(call, 7).
control_functor(call, 8).

%!  reserved_functor(+Name, +Arity) is semidet.
%
%   Name/Arity is a control construct (control_functor/2), or `:`/N or
%   `@`/N or call/N (N >= 1) of any arity.  A closure M:F or @(F, M) called
%   with extra arguments becomes a goal `:`(M, F, X, ...) or `@`(F, M, X,
%   ...), and call/9 and higher are meta-calls too, so none of these names
%   may be defined, declared, taken for a world fact or accepted as an
%   allowed call: a data file could otherwise make `:`/3 an allowed name and
%   run system:shell/1 through call(system:shell, X).

reserved_functor(N, A) :- control_functor(N, A), !.
reserved_functor(:, _).
reserved_functor(@, _).
reserved_functor(call, A) :- A >= 1.

%   nondeterministic_goal(+Goal, -Source) is semidet.
%
%   Goal can answer differently from one run to the next although the
%   user's seed is the same; Source says what it reads: `random`
%   (random_goal/1), `clock` (get_time/1, statistics/0,2, or arithmetic
%   with the functions cputime/0 or realtime/0), `os_random`
%   (crypto_n_random_bytes/2, uuid/1,2: the operating system's entropy) or
%   `engine` (the engine's global variables, nb_getval/2, b_getval/2,
%   nb_current/2, which hold relnav's own call state, and gensym/2's
%   counters).  Data must be deterministic: same seed, same output.

nondeterministic_goal(G, Source) :-
    (   random_goal(G)
    ->  Source = random
    ;   functor(G, N, A),
        (   state_predicate(N, A, Source0)
        ->  Source = Source0
        ;   evaluates(N, A),
            sub_term(E, G), clock_function(E)
        ->  Source = clock
        )
    ).

state_predicate(get_time, 1, clock).
state_predicate(statistics, 2, clock).
state_predicate(statistics, 0, clock).
state_predicate(crypto_n_random_bytes, 2, os_random).
state_predicate(uuid, 1, os_random).
state_predicate(uuid, 2, os_random).
state_predicate(nb_getval, 2, engine).
state_predicate(b_getval, 2, engine).
state_predicate(nb_current, 2, engine).
state_predicate(gensym, 2, engine).
state_predicate(reset_gensym, 0, engine).
state_predicate(reset_gensym, 1, engine).

%   random_goal(+Goal) is semidet.
%
%   Goal uses SWI-Prolog's random number generator: a predicate of
%   library(random) (random/1, random_between/3, random_member/2,
%   random_permutation/2, maybe/0, ...), set_random/1 or random_property/1,
%   or a goal that evaluates arithmetic (is/2, the comparisons,
%   sum_list/2, max_list/2, min_list/2) with the function random/1 or
%   random_float/0 in its arguments.  relnav does not seed that generator
%   from the user's seed, so data may not draw from it (see
%   relnav_bridge's bounded_call/3 for expressions built at run time).

random_goal(G) :-
    functor(G, N, A),
    (   random_predicate(N, A)
    ->  true
    ;   evaluates(N, A)
    ->  sub_term(E, G), random_function(E), !
    ).

% nondeterministic_template(+Template, -Source): an aggregate_all/3
% template that evaluates a random or clock function (sum/1, max/1,2,
% min/1,2 evaluate their first argument).
nondeterministic_template(T, Source) :-
    compound(T),
    functor(T, N, A),
    memberchk(N/A, [sum/1, max/1, min/1, max/2, min/2]),
    arg(1, T, E),
    (   sub_term(F, E), random_function(F)
    ->  Source = random
    ;   sub_term(F, E), clock_function(F)
    ->  Source = clock
    ).

random_template(T) :- nondeterministic_template(T, random).

random_function(F) :- nonvar(F), ( F = random(_) -> true ; F == random_float ).

clock_function(F) :- nonvar(F), ( F == cputime -> true ; F == realtime ).

% The exports of library(random) (kept here: loading the library to ask
% would cost every start-up; a plunit test checks the list against it) and
% the generator's built-ins.
random_predicate(N, A) :-
    memberchk(N/A, [random/1, random/3, random_between/3, random_member/2, random_select/3,
                    random_subseq/3, random_permutation/2, random_perm2/4, random_numlist/4,
                    randset/3, randseq/3, maybe/0, maybe/1, maybe/2, getrand/1, setrand/1,
                    set_random/1, random_property/1]).

evaluates(N, A) :-
    memberchk(N/A, [(is)/2, (<)/2, (>)/2, (=<)/2, (>=)/2, (=:=)/2, (=\=)/2,
                    sum_list/2, sumlist/2, max_list/2, min_list/2]).

%!  apply_closure(+Goal, -Closure, -Call) is semidet.
%
%   Goal is a call of a meta-predicate that calls its first argument,
%   Closure, with extra arguments: library(apply)'s maplist/2..5,
%   include/3, exclude/3, partition/4, convlist/3 or foldl/4..6 (Call is
%   the goal Closure stands for, with fresh variables as its extra
%   arguments), call/2..8 (Call is Closure with the goal's other arguments
%   added), or call/1, once/1, ignore/1 or not/1 (Call is Closure).  Call is
%   `none` if Closure is not callable, is a variable (unbound, or
%   `'$VAR'(Name)` as read_data_file/3 gives a clause's variables) or is
%   module-qualified (qualified_closure/1: M:F, @(F, M), or any `:` or `@`
%   term, whose expansion `:`(M, F, X) would pass for an ordinary goal but
%   runs M:F(X)).

apply_closure(G, C, Call) :-
    callable(G),
    functor(G, N, A),
    apply_meta(N, A, Extra),
    arg(1, G, C),
    (   ( var(C) ; C = '$VAR'(_) )
    ->  Call = none
    ;   qualified_closure(C)
    ->  Call = none
    ;   callable(C)
    ->  (   N == call
        ->  G =.. [_, _|Xs]
        ;   length(Xs, Extra)
        ),
        C =.. L0,
        append(L0, Xs, L),
        Call =.. L
    ;   Call = none
    ).

% qualified_closure(+Closure): Closure is a `:`/N or `@`/N term (a module
% qualification, or the partial closure `:`, `:`(M), `@` or `@`(F) that the
% extra arguments complete into one).
qualified_closure(C) :-
    callable(C),
    functor(C, N, _),
    ( N == (:) -> true ; N == (@) ).

apply_meta_extra(G, Extra) :-
    functor(G, N, A),
    apply_meta(N, A, Extra).

% apply_meta(?Name, ?Arity, ?Extra): the meta-predicate Name/Arity calls its
% first argument with Extra more arguments.
apply_meta(call, 1, 0).
apply_meta(call, 2, 1).
apply_meta(call, 3, 2).
apply_meta(call, 4, 3).
apply_meta(call, 5, 4).
apply_meta(call, 6, 5).
apply_meta(call, 7, 6).
apply_meta(call, 8, 7).
apply_meta(once, 1, 0).
apply_meta(ignore, 1, 0).
apply_meta(not, 1, 0).
apply_meta(maplist, 2, 1).
apply_meta(maplist, 3, 2).
apply_meta(maplist, 4, 3).
apply_meta(maplist, 5, 4).
apply_meta(include, 3, 1).
apply_meta(exclude, 3, 1).
apply_meta(partition, 4, 1).
apply_meta(convlist, 3, 2).
apply_meta(foldl, 4, 3).
apply_meta(foldl, 5, 4).
apply_meta(foldl, 6, 5).

% A built-in, or a library predicate that data modules import through
% relnav_data_lib (sum_list/2, nth1/3, pairs_keys_values/3, ...), that is not a
% meta-predicate and that library(sandbox) accepts.
%   internal_name(+Name) is semidet.
%
%   Name begins with `$`: SWI-Prolog's internal predicates (its boot and
%   system code: '$moded_wrap_tabled'/5 wraps a predicate with any goal,
%   '$cache_file_found'/4 rewrites where libraries load from, ...).  They
%   are never callable from data, whatever library(sandbox) accepts.

internal_name(N) :-
    atom(N),
    sub_atom(N, 0, 1, _, '$').

visible_safe(G) :-
    (   predicate_property(system:G, built_in)
    ->  M = system
    ;   predicate_property(relnav_data_lib:G, imported_from(_))
    ->  M = relnav_data_lib
    ),
    \+ predicate_property(M:G, meta_predicate(_)),
    catch(safe_goal(M:G), _, fail).

%   blocking(+Name, +Arity) is semidet.
%
%   Built-ins that library(sandbox) accepts but that do not belong in data:
%   they block or wait (sleep/1, threads, mutexes, message queues, reading a
%   stream, waiting for input), create files, or change the engine's global
%   state (abort/0, tables, caches), or print through the message system
%   and its hooks (print_message/2).

%!  declared_foreign(+Kind, +Name, +Arity) is semidet.
%
%   A domain may not declare Name/Arity as Kind (`world_predicate` or
%   `background`): it is reserved (reserved_functor/2: a control
%   construct, `:`/N, `@`/N or call/N), a built-in, or a predicate data modules see
%   through relnav_data_lib (lists, apply, aggregate, pairs, ordsets), or,
%   for `background`, any library predicate.  A call of a declared
%   predicate is allowed in rule bodies unchecked, and a name the world or
%   the domain's clauses do not define resolves to that predicate.  (World
%   predicates may share a name with a predicate of another library, as
%   floor/2 does with library(quintus): the world defines them.)

declared_foreign(Kind, N, A) :-
    functor(G, N, A),
    (   reserved_functor(N, A)
    ->  true
    ;   predicate_property(system:G, built_in)
    ->  true
    ;   data_lib_export(N/A)
    ->  true
    ;   Kind == background
    ->  system_or_library(G)
    ).

% data_lib_export(?PI): PI is exported by a library of data_library/2 (kept
% once computed: safe_body/3 asks for every call of an allowed predicate).
:- dynamic data_lib_exports/1.
data_lib_export(PI) :-
    (   data_lib_exports(PIs)
    ->  true
    ;   findall(PI0, ( data_library(_, M), module_property(M, exports(Es)), member(PI0, Es) ), L),
        sort(L, PIs),
        assertz(data_lib_exports(PIs))
    ),
    (   ground(PI) -> memberchk(PI, PIs) ; member(PI, PIs) ).

% system_or_library(+Goal): Goal is a built-in or a library predicate, not
% a user's predicate that only shares a prefix with one (`opens/2`, `seen/1`).
system_or_library(G) :-
    (   predicate_property(system:G, defined)
    ->  true
    ;   functor(G, N, A),
        catch('$find_library'(_, N, A, _, _), _, fail)
    ).

blocking(sleep, 1).
blocking(abort, 0).
blocking(cancel_halt, 1).
blocking(abolish_all_tables, 0).
blocking(gc_file_search_cache, 1).
blocking(wait_for_input, 3).
blocking(prompt, 2).
blocking(N, _) :-
    member(Prefix, [thread_, mutex_, message_queue_, with_mutex, tmp_file, tty_, alarm,
                    call_with_time_limit, set_stream, set_input, set_output, see, tell,
                    told, seen, halt, shell, open, close, wait_for, read_pending, peek_]),
    sub_atom(N, 0, _, _, Prefix), !.
blocking(N, A) :-
    memberchk(N/A, [read/1, read/2, read_term/2, read_term/3, read_clause/3, get_char/1,
                    get_char/2, get_code/1, get_code/2, get_byte/1, get_byte/2, get0/1,
                    get0/2, get/1, get/2, get_single_char/1, skip/1, skip/2,
                    print_message/2]).

safe_pair(A, B, Al, M, O) :-
    safe_body(A, Al, M, OA),
    (   OA == none
    ->  safe_body(B, Al, M, O)
    ;   O = OA
    ).

%!  data_error(+File, +Line, +Format-Args, +Term) is det.
%!  data_error(+Kind, +File, +Line, +Format-Args, +Term) is det.
%
%   Throw relnav_error(Kind, File, Line, Message, TermText); Kind is `input`
%   (malformed data, the default) or `unsafe` (a term that could run code).

data_error(File, Line, Fmt-Args, Term) :-
    data_error(input, File, Line, Fmt-Args, Term).

data_error(Kind, File, Line, Fmt-Args, Term) :-
    bounded_format(Fmt, Args, Msg),
    (   var(Term) -> TermText = "_"
    ;   term_text(Term, true, 12, TermText)
    ),
    throw(relnav_error(Kind, File, Line, Msg, TermText)).

%   bounded_format(+Format, +Args, -Text): format/3, with every compound
%   argument of a ~q, ~w or ~p directive written as term_text/4 writes it,
%   so that a message quoting a term stays readable however deep or wide
%   the term (a clause may be nested 1,000 levels deep).
bounded_format(Fmt, Args, Text) :-
    (   is_list(Args)
    ->  string_codes(Fmt, Cs),
        bounded_directives(Cs, Args, Cs1, Args1),
        string_codes(Fmt1, Cs1),
        format(string(Text), Fmt1, Args1)
    ;   format(string(Text), Fmt, Args)
    ).

% bounded_directives(+Codes, +Args, -Codes1, -Args1): the format Codes and
% its Args with each compound argument of ~q, ~w and ~p replaced by its
% bounded text under ~w.  Other directives keep their arguments (~W and ~*c
% consume two, ~n, ~t, ~|, ~+ and ~~ none, the rest one).
bounded_directives([], As, [], As).
bounded_directives([0'~|Cs0], As0, Out, As) :- !,
    (   Cs0 = [0'*|Cs1], As0 = [N|As1]
    ->  Pre = [0'*], As = [N|As2]
    ;   Cs0 = [0'`, Fill|Cs1]
    ->  Pre = [0'`, Fill], As1 = As0, As = As2
    ;   digits(Cs0, Pre, Cs1), As1 = As0, As = As2
    ),
    (   Cs1 = [D|Cs2]
    ->  (   memberchk(D, `qwp`), As1 = [X|As3], compound(X)
        ->  ( D == 0'q -> Q = true ; Q = false ),
            term_text(X, Q, 12, Text),
            Out = [0'~, 0'w|Out1], As2 = [Text|As4]
        ;   directive_arity(D, K),
            length(Taken, K), append(Taken, As3, As1)
        ->  append([0'~|Pre], [D|Out1], Out), append(Taken, As4, As2)
        ;   append([0'~|Pre], [D|Out1], Out), As3 = As1, As2 = As4      % arguments missing: format/3 says so
        ),
        bounded_directives(Cs2, As3, Out1, As4)
    ;   Out = [0'~|Pre], As2 = As1
    ).
bounded_directives([C|Cs], As0, [C|Out], As) :-
    bounded_directives(Cs, As0, Out, As).

digits([C|Cs], [C|Ds], Rest) :- code_type(C, digit), !, digits(Cs, Ds, Rest).
digits(Cs, [], Cs).

directive_arity(D, 0) :- memberchk(D, `nt|+~`), !.
directive_arity(0'W, 2) :- !.
directive_arity(_, 1).

%!  term_text(+Term, +Quoted, +Depth, -Text) is det.
%
%   Text is Term written for an error message (Quoted: writeq/1 style or
%   write/1 style, variables as read by their names, other variables as
%   `_`): in full if that is short (at most 400 characters), else with
%   SWI-Prolog's max_depth(Depth) write option (`...` for what is deeper or
%   further down a list) and, if still longer, cut at 400 characters.

term_text(T0, Q, D, Text) :-
    copy_term(T0, T),
    term_variables(T, Vs),
    maplist(=('$VAR'('_')), Vs),
    term_text_(T, Q, D, Text).

term_text_(T, Q, D, Text) :-
    Opts = [quoted(Q), numbervars(true), portray(false)],
    Max = 400,
    (   term_size(T, S), S =< Max,
        format(string(Full), '~W', [T, Opts]),
        string_length(Full, L), L =< Max
    ->  Text = Full
    ;   format(string(Short), '~W', [T, [max_depth(D)|Opts]]),
        (   string_length(Short, L), L > Max
        ->  sub_string(Short, 0, Max, _, S0), string_concat(S0, "...", Text)
        ;   Text = Short
        )
    ).

%!  load_data_file(+File, +Module, +Options) is det.
%
%   Read File with read_data_file/3 and add its clauses to Module (created as
%   a data module seeing only `system`).  Either every clause is added or,
%   on an error, none is (the module is left as it was).  Extra option:
%   vocabulary(List) of Name/Arity the file may define (default: any).

load_data_file(File, Module, Options) :-
    read_data_file(File, Options, Terms),
    option(vocabulary(Vocab), Options, any),
    maplist(check_vocab(File, Vocab), Terms),
    maplist(unbind_clause, Terms, Clauses),
    relnav_bridge:data_module(Module),
    forall(member(C, Clauses), relnav_bridge:add_module_facts(Module, [C])).

check_vocab(_, any, _) :- !.
check_vocab(File, Vocab, t(T, Line, _)) :-
    clause_head(T, H),
    functor(H, N, A),
    (   memberchk(N/A, Vocab)
    ->  true
    ;   data_error(File, Line, "~w/~w is not in the vocabulary of this file"-[N, A], T)
    ).

unbind_clause(t(T, _, _), C) :-
    varnumbers_names(T, C0, _),
    varnumbers(C0, 0, C).
