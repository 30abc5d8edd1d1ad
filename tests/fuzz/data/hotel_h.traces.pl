% relnav traces: trace(Id, World, Start), step(TraceId, Index, Facts, Action).
trace(1, hotel_h, r2).
step(1, 0, [in(r2), vPass(r2), con(r2, r1), main(r1), con(r2, r3), eExit(r3), con(r2, r4), hPass(r4), floor(r2, 0), floor(r2, 1), floor(r1, 0), floor(r3, 1), floor(r4, 1)], gotoVPLC(r2, r1)).
trace(2, hotel_h, r3).
step(2, 0, [in(r3), eExit(r3), con(r3, r2), vPass(r2), floor(r3, 1), floor(r2, 0), floor(r2, 1)], gotoEEVP(r3, r2)).
step(2, 1, [in(r2), vPass(r2), con(r2, r1), main(r1), con(r2, r3), eExit(r3), con(r2, r4), hPass(r4), floor(r2, 0), floor(r2, 1), floor(r1, 0), floor(r3, 1), floor(r4, 1)], gotoVPLC(r2, r1)).
trace(3, hotel_h, r4).
step(3, 0, [in(r4), hPass(r4), con(r4, r2), vPass(r2), con(r4, r5), ro(r5), con(r4, r6), vPass(r6), floor(r4, 1), floor(r2, 0), floor(r2, 1), floor(r5, 1), floor(r6, 0), floor(r6, 1)], gotoHPVP(r4, r2)).
step(3, 1, [in(r2), vPass(r2), con(r2, r1), main(r1), con(r2, r3), eExit(r3), con(r2, r4), hPass(r4), floor(r2, 0), floor(r2, 1), floor(r1, 0), floor(r3, 1), floor(r4, 1)], gotoVPLC(r2, r1)).
trace(4, hotel_h, r4).
step(4, 0, [in(r4), hPass(r4), con(r4, r2), vPass(r2), con(r4, r5), ro(r5), con(r4, r6), vPass(r6), floor(r4, 1), floor(r2, 0), floor(r2, 1), floor(r5, 1), floor(r6, 0), floor(r6, 1)], gotoHPVP(r4, r6)).
step(4, 1, [in(r6), vPass(r6), con(r6, r1), main(r1), con(r6, r4), hPass(r4), floor(r6, 0), floor(r6, 1), floor(r1, 0), floor(r4, 1)], gotoVPLC(r6, r1)).
trace(5, hotel_h, r5).
step(5, 0, [in(r5), ro(r5), con(r5, r4), hPass(r4), floor(r5, 1), floor(r4, 1)], gotoRHP(r5, r4)).
step(5, 1, [in(r4), hPass(r4), con(r4, r2), vPass(r2), con(r4, r5), ro(r5), con(r4, r6), vPass(r6), floor(r4, 1), floor(r2, 0), floor(r2, 1), floor(r5, 1), floor(r6, 0), floor(r6, 1)], gotoHPVP(r4, r2)).
step(5, 2, [in(r2), vPass(r2), con(r2, r1), main(r1), con(r2, r3), eExit(r3), con(r2, r4), hPass(r4), floor(r2, 0), floor(r2, 1), floor(r1, 0), floor(r3, 1), floor(r4, 1)], gotoVPLC(r2, r1)).
trace(6, hotel_h, r5).
step(6, 0, [in(r5), ro(r5), con(r5, r4), hPass(r4), floor(r5, 1), floor(r4, 1)], gotoRHP(r5, r4)).
step(6, 1, [in(r4), hPass(r4), con(r4, r2), vPass(r2), con(r4, r5), ro(r5), con(r4, r6), vPass(r6), floor(r4, 1), floor(r2, 0), floor(r2, 1), floor(r5, 1), floor(r6, 0), floor(r6, 1)], gotoHPVP(r4, r6)).
step(6, 2, [in(r6), vPass(r6), con(r6, r1), main(r1), con(r6, r4), hPass(r4), floor(r6, 0), floor(r6, 1), floor(r1, 0), floor(r4, 1)], gotoVPLC(r6, r1)).
trace(7, hotel_h, r6).
step(7, 0, [in(r6), vPass(r6), con(r6, r1), main(r1), con(r6, r4), hPass(r4), floor(r6, 0), floor(r6, 1), floor(r1, 0), floor(r4, 1)], gotoVPLC(r6, r1)).
