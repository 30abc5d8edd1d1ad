% Lookahead as ACE writes it: lookahead(Literal, Spec) with #[c1,...]
% constant lists, +- modes and _ inside Spec, two lookaheads for one
% literal (bond/4: the element or the type of the bonded atom), and
% max_lookahead/1 to chain atm -> bond -> atm in one refinement.
load(key).
predict(muta(+M,-C)).
typed_language(yes).
type(muta(mol,class)).
type(atm(mol,atom,element,atype,charge)).
type(bond(mol,atom,atom,btype)).
rmode(5: atm(+M,-A,#[c,n,o],_,_)).
rmode(5: bond(+M,+A1,+-A2,#[1,2])).
lookahead(atm(M,A,_,_,_), bond(M,A,+-B,#[1,2])).
lookahead(bond(M,A1,A2,_), atm(M,A2,#[c,n,o],_,_)).
lookahead(bond(M,A1,A2,_), atm(M,A2,_,#[22,38,40],_)).
max_lookahead(2).
minimal_cases(1).
