/* ACE settings with block comments,
   several settings per line and the usual I/O settings */
load(models). talking(4). tilde_mode(classify).
output_options([c45,prolog]).
classes([active,inactive]).
typed_language(yes).
type(atm(atomid,element,charge)). type(bond(atomid,atomid,btype)).
type(heavy(atomid)). type(nbonds(atomid,count)).
type(charged(atomid)).
rmode(5: atm(-A, #, -C)).
rmode(5: bond(+A, -B, #)).
rmode(3: heavy(+A)).
rmode(3: charged(+A)).
rmode(3: (nbonds(+A, -N), +N >= #)).
lookahead(atm(_, _, C), +C =< #).
minimal_cases(3).
exhaustive_lookahead(1).
