% The settings of the ACE user manual that do not change what is learned are
% accepted (with a note); those that do are used.
load(models).
talking(0).
tilde_mode(classify).
use_packs(ilp).
output_options([c45,prolog]).
warmode(worn(+-X)).
classes([fix,sendback,ok]).
typed_language(yes).
type(replaceable(comp)).
type(not_replaceable(comp)).
type(worn(comp)).
rmode(replaceable(+X)).
rmode(not_replaceable(+X)).
rmode(worn(+-X)).
max_lookahead(1).
minimal_cases(1).
heuristic(gain).
pruning(none).
confidence_level(0.25).
