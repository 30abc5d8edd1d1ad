:- module(relnav_data_lib, []).
/** <module> The library predicates that data modules see

A data module (relnav_bridge:data_module/1) has `system` as its base and
the flag `unknown` set to `fail`, so a world or example module that lacks
some label's facts simply fails on it.  With `unknown = fail` SWI-Prolog
does not autoload, so background knowledge would silently fail on every
library predicate (aggregate_all/3, sum_list/2, ...).  Data modules
therefore also inherit from this module, which defines nothing itself and
only imports the libraries below: their exported predicates are visible in
every data module, and a data module's own definition of the same name
takes precedence.  Which of them a loaded clause may call is still decided
by the safe reader (library(sandbox)).
*/

:- set_module(base(system)).      % not user: data modules must not see user's predicates
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
