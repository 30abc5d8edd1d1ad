% Key layout with the target defined by background rules (no target facts
% in the .kb): every key that is the first argument of a .kb fact is an
% example; its class is the first answer of reading/2 over its facts and
% the background.  No classes/1: the classes are the answers met, in order.
load(key).
predict(reading(+K,-C)).
typed_language(yes).
type(reading(key,class)).
type(colour(key,col)).
type(score(key,num)).
rmode(colour(+K,#)).
minimal_cases(1).
