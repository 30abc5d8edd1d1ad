:- module(relnav_tilde, []).
/** <module> The tree learner's Prolog side, in one place

Re-exports the modules of relnav's TILDE learner, one concept each:

  - relnav_tilde_data: data sets (examples, keyed facts, background);
  - relnav_ace_read: reading ACE's settings, knowledge bases and background;
  - relnav_coverage: node sets and coverage counting (query packs);
  - relnav_clause_text: clause text for saved programs.

Python calls `relnav_tilde:P(...)` for any exported P of these.
*/

:- reexport(relnav_tilde_data).
:- reexport(relnav_ace_read).
:- reexport(relnav_coverage).
:- reexport(relnav_clause_text).
