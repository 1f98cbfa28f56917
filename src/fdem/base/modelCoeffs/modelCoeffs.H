/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::modelCoeffs

Description
    The coefficients of a run-time selected model: named scalars and words,
    as the OpenFOAM side reads them from a <model>Coeffs sub-dictionary.
    Lookups name the model, the entry and what is allowed when they fail,
    so that the OpenFOAM side can report a FatalIOError with them.

Usage
    \code
    fdem::modelCoeffs c("cohesiveCoeffs");
    c.set("ft", 3.5e6);
    double ft = c.get("ft", 0, fdem::modelCoeffs::above);  // > 0
    double a  = c.getOrDefault("a", 0.63);
    \endcode

\*---------------------------------------------------------------------------*/

#ifndef fdem_modelCoeffs_H
#define fdem_modelCoeffs_H

#include "error.H"

#include <map>
#include <set>
#include <string>

namespace fdem
{

class modelCoeffs
{
public:

    //- Range checks of get()
    enum check { any, above, atLeast };

private:

    //- Name used in messages, e.g. "cohesiveCoeffs"
    std::string name_;

    std::map<std::string, double> scalars_;
    std::map<std::string, std::string> words_;

    //- The keys a model asked for (get, getOrDefault, found...): an
    //  entry no model asks for is a misspelt or a foreign one
    mutable std::set<std::string> asked_;

    //- A word where a number belongs (or the reverse) is an error, not
    //  the default nor "missing"
    void notAWord(const std::string& key) const
    {
        const auto w = words_.find(key);
        if (w != words_.end())
        {
            throw error(msg("entry '", key, "' = ", w->second, " in ", name_,
                ": allowed a number"));
        }
    }

    void checkRange(const std::string& key, double v, double lower, check c) const
    {
        if ((c == above && !(v > lower)) || (c == atLeast && !(v >= lower)))
        {
            throw error
            (
                msg("entry '", key, "' = ", v, " in ", name_, ": allowed ",
                    c == above ? "> " : ">= ", lower)
            );
        }
    }

public:

    explicit modelCoeffs(const std::string& name = "coeffs")
    :
        name_(name)
    {}

    const std::string& name() const { return name_; }

    void set(const std::string& key, double v) { scalars_[key] = v; }
    void setWord(const std::string& key, const std::string& w) { words_[key] = w; }

    bool found(const std::string& key) const
    {
        asked_.insert(key);
        return scalars_.count(key) || words_.count(key);
    }

    //- A required scalar, range-checked
    double get(const std::string& key, double lower = 0, check c = any) const
    {
        asked_.insert(key);
        notAWord(key);
        const auto it = scalars_.find(key);
        if (it == scalars_.end())
        {
            throw error(msg("entry '", key, "' missing in ", name_));
        }
        checkRange(key, it->second, lower, c);
        return it->second;
    }

    //- An optional scalar, range-checked when given
    double getOrDefault
    (
        const std::string& key,
        double deflt,
        double lower = 0,
        check c = any
    ) const
    {
        asked_.insert(key);
        notAWord(key);
        const auto it = scalars_.find(key);
        if (it == scalars_.end()) return deflt;
        checkRange(key, it->second, lower, c);
        return it->second;
    }

    //- An optional word
    std::string getWordOrDefault(const std::string& key, const std::string& d) const
    {
        asked_.insert(key);
        const auto n = scalars_.find(key);
        if (n != scalars_.end())
        {
            throw error(msg("entry '", key, "' = ", n->second, " in ", name_,
                ": allowed a word"));
        }
        const auto it = words_.find(key);
        return it == words_.end() ? d : it->second;
    }

    //- Throws fdem::error for the first entry no one asked for, naming
    //  the ones asked for (a model calls nothing after its constructor)
    void checkAllAsked(const std::string& what) const
    {
        auto refuse = [&](const std::string& key)
        {
            std::string allowed;
            for (const std::string& k : asked_)
            {
                allowed += (allowed.empty() ? "" : " ") + k;
            }
            throw error(msg("unknown entry '", key, "' in ", name_, " (",
                what, "): allowed (", allowed, ")"));
        };
        for (const auto& e : scalars_) if (!asked_.count(e.first)) refuse(e.first);
        for (const auto& e : words_) if (!asked_.count(e.first)) refuse(e.first);
    }

    const std::map<std::string, double>& scalars() const { return scalars_; }
    const std::map<std::string, std::string>& words() const { return words_; }
};

} // End namespace fdem

#endif
