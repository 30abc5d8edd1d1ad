% Untyped type/1 arguments: eq/2 and member/2 are declared with variables
% for types, so their arguments fit any type (here a count and a colour).
load(key).
predict(shop(+K,-C)).
typed_language(yes).
type(shop(key,class)).
type(size(key,count)).
type(colour(key,col)).
type(eq(X,Y)).
type(member(_,_)).
type(warm(key)).
rmode(1: (size(+K,-S), eq(+S,#[1,2,3]))).
rmode(1: (colour(+K,-C), eq(+C,#[red,blue]))).
rmode(warm(+K)).
minimal_cases(1).
