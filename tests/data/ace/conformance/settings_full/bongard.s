% A settings file as a user of ACE writes one for a batch run: besides the
% language bias, the I/O and run-control settings of the ACE user manual
% (talking, output, sampling, query packs, execute/1 commands) and settings
% only Warmr reads.  None of the execute/1 lines is run.
load(key).
talking(3).
tilde_mode(classify).
use_packs(ilp).
output_options([c45,c45c,c45e,lp,prolog]).
write_predictions([testing,distribution]).
sampling_strategy(none).
resume(off).
query_batch_size(50000).
transform_queries(once).
random_test_set(0).
leave_out(false).
report_timings(off).
predict(bongard(+B,-C)).
typed_language(yes).
type(bongard(pic,class)).
type(triangle(pic,obj)).
type(square(pic,obj)).
type(circle(pic,obj)).
type(in(pic,obj,obj)).
type(config(pic,obj,dir)).
rmode(5: triangle(+P,+-S)).
rmode(5: square(+P,+-S)).
rmode(5: circle(+P,+-S)).
rmode(5: in(+P,+S1,+-S2)).
rmode(5: config(+P,+S,#)).
max_lookahead(1).
minimal_cases(1).
heuristic(gainratio).
pruning(c45_safe_pruning).
confidence_level(0.25).
accuracy(1.0).
granularity(10).
discretization(bounds(4)).
% Warmr's settings (frequent patterns, not trees)
warmode_key(bongard(_)).
warmode(triangle(+P,-S)).
warmr_maxdepth(4).
minfreq(0.1).
% run-control commands of a batch run: never run by relnav
execute(t).
execute(nfold(tilde,10)).
execute(quit).
