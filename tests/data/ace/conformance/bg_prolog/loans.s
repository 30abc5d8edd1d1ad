% Background in ordinary Prolog style: the target and a mode use helper
% predicates; bodies have disjunctions, negation and arithmetic on the
% numbers of the facts; the background has facts about a key the .kb never
% mentions.
load(key).
predict(loan(+C,-D)).
typed_language(yes).
type(loan(client,decision)).
type(job(client,work)).
type(risky(client)).
type(ratio(client,num)).
rmode(risky(+C)).
rmode(job(+C,#)).
rmode(1: (ratio(+C,-R), +R > #)).
minimal_cases(1).
