/*---------------------------------------------------------------------------*\
  fdemFoam: the FDEM core (plain C++17, no OpenFOAM headers)

Class
    fdem::stateWriter, fdem::stateReader

Description
    Binary archives of the solid's state for restart. A class lists its
    state once, in a template

        template<class Archive> void transferState(Archive& ar)
        { ar(x_); ar(time_); ... }

    which writes with a stateWriter and reads with a stateReader: one list
    of members for both directions. Values are trivially copyable types,
    std::vector and std::array of them; written in the machine's byte
    order (a restart on the machine, or one like it, that wrote them).
    A reader that finds the stream short, or a vector's length other than
    the one it must have (expect()), throws fdem::error naming what.

\*---------------------------------------------------------------------------*/

#ifndef fdem_stateArchive_H
#define fdem_stateArchive_H

#include "error.H"

#include <array>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace fdem
{

class stateWriter
{
    std::ostream& os_;

    template<class T>
    void raw(const T* p, const size_t n)
    {
        os_.write(reinterpret_cast<const char*>(p), std::streamsize(n*sizeof(T)));
    }

public:

    explicit stateWriter(std::ostream& os) : os_(os) {}

    template<class T>
    void operator()(const T& v)
    {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        raw(&v, 1);
    }

    template<class T>
    void operator()(const std::vector<T>& v)
    {
        const std::uint64_t n = v.size();
        raw(&n, 1);
        if constexpr (std::is_trivially_copyable<T>::value)
        {
            raw(v.data(), v.size());
        }
        else
        {
            for (const T& e : v) (*this)(e);
        }
    }

    template<class T, size_t N>
    void operator()(const std::array<std::vector<T>, N>& a)
    {
        for (const auto& v : a) (*this)(v);
    }

    //- A named section: a reader checks it is where it expects
    void section(const std::string& name)
    {
        const std::uint64_t n = name.size();
        raw(&n, 1);
        raw(name.data(), name.size());
    }

    bool good() const { return bool(os_); }
};


class stateReader
{
    std::istream& is_;
    std::string what_;

    template<class T>
    void raw(T* p, const size_t n)
    {
        is_.read(reinterpret_cast<char*>(p), std::streamsize(n*sizeof(T)));
        if (!is_)
        {
            throw error(msg(what_, ": the state ends early (a file cut short,"
                " or written for another mesh or by another version)"));
        }
    }

public:

    //- what: the file, for the messages
    stateReader(std::istream& is, const std::string& what)
    :
        is_(is),
        what_(what)
    {}

    template<class T>
    void operator()(T& v)
    {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        raw(&v, 1);
    }

    template<class T>
    void operator()(std::vector<T>& v)
    {
        std::uint64_t n = 0;
        raw(&n, 1);
        if (n > (std::uint64_t(1) << 40))
        {
            throw error(msg(what_, ": a vector of ", n, " entries: not a"
                " state of this version"));
        }
        v.resize(n);
        if constexpr (std::is_trivially_copyable<T>::value)
        {
            raw(v.data(), v.size());
        }
        else
        {
            for (T& e : v) (*this)(e);
        }
    }

    template<class T, size_t N>
    void operator()(std::array<std::vector<T>, N>& a)
    {
        for (auto& v : a) (*this)(v);
    }

    //- Read a section name written by stateWriter::section; throws if it
    //  is not the one expected
    void section(const std::string& name)
    {
        std::uint64_t n = 0;
        raw(&n, 1);
        std::string s(n < 256 ? n : 0, ' ');
        if (n < 256) raw(&s[0], n);
        if (s != name)
        {
            throw error(msg(what_, ": section '", name, "' expected, found '",
                s, "' (a state written with other physics switched on, or"
                " by another version)"));
        }
    }

    //- Throw unless a read value is the one this run has
    template<class T>
    void expect(const T& found, const T& wanted, const std::string& name) const
    {
        if (!(found == wanted))
        {
            throw error(msg(what_, ": ", name, " ", found, " in the state, ",
                wanted, " in this run: a state of another mesh or set-up"));
        }
    }
};

} // End namespace fdem

#endif
