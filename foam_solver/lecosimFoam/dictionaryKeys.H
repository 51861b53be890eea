/*---------------------------------------------------------------------------*\
  lecosim - Lagrangian-Eulerian co-simulation of gas-solid fluidized beds

Function
    Foam::checkKeywords

Description
    No silent fallbacks: every keyword of a dictionary the solver reads must be
    one it knows. A misspelt optional keyword would otherwise be ignored and
    its default used without a word (a misspelt solidsAveraging selected
    centreCounting, the scheme with ten times the pressure noise).

    checkKeywords stops with a FatalIOError (file and line of the entry) that
    names the unknown keyword, the closest valid one when it looks like a
    misspelling, and every valid keyword.

SourceFiles
    dictionaryKeys.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryKeys_H
#define dictionaryKeys_H

#include "dictionary.H"
#include "wordList.H"

namespace Foam
{

//- FatalIOError for the first entry of dict whose keyword is not one of valid;
//  `what` names the dictionary ("constant/couplingProperties"), `hint` is added
//  to the message when not empty
void checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const string& what,
    const string& hint = ""
);

//- The closest word of valid to key (case-insensitive edit distance), or an
//  empty word when none is close enough to be a misspelling of it
word closestKeyword(const word& key, const wordList& valid);

} // End namespace Foam

#endif
