/*---------------------------------------------------------------------------*\
  lecosim - see dictionaryKeys.H
\*---------------------------------------------------------------------------*/

#include "dictionaryKeys.H"
#include "error.H"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace
{

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t above = row[j];
            const bool same =
                std::tolower(static_cast<unsigned char>(a[i - 1]))
             == std::tolower(static_cast<unsigned char>(b[j - 1]));
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

} // namespace


Foam::word Foam::closestKeyword(const word& key, const wordList& valid)
{
    word best;
    std::size_t bestDistance = std::max<std::size_t>(2, key.size()/3) + 1;
    for (const word& candidate : valid)
    {
        const std::size_t d = editDistance(key, candidate);
        if (d < bestDistance)
        {
            best = candidate;
            bestDistance = d;
        }
    }
    return best;
}


void Foam::checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const string& what,
    const string& hint
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (valid.found(key))
        {
            continue;
        }
        wordList sorted(valid);
        Foam::sort(sorted);
        std::string list;
        for (const word& w : sorted)
        {
            list += (list.empty() ? "" : ", ") + w;
        }
        const word close = closestKeyword(key, valid);
        // the entry's own file and line
        if (e.isDict())
        {
            FatalIOErrorInFunction(e.dict());
        }
        else
        {
            FatalIOErrorInFunction(e.stream());
        }
        FatalIOError
            << what.c_str() << ": unknown keyword '" << key.c_str() << "'"
            << (close.empty() ? std::string() : " (did you mean " + close + "?)").c_str()
            << "; valid keywords: " << list.c_str()
            << (hint.empty() ? std::string() : "\n    " + hint).c_str()
            << exit(FatalIOError);
    }
}
