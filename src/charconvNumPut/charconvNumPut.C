/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | beamContact: finite volume beams in contact
   \\    /   O peration     |
    \\  /    A nd           | Copyright (C) 2026 beamContact developers
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of beamContact, built on OpenFOAM, and is distributed
    under the GNU General Public License version 3 or later.
\*---------------------------------------------------------------------------*/

#include "charconvNumPut.H"

#include <algorithm>
#include <charconv>
#include <ios>
#include <locale>
#include <system_error>

// * * * * * * * * * * * * * * * Local Classes * * * * * * * * * * * * * * * //

namespace
{

//- num_put<char> that writes doubles in the general format by to_chars
class charconvNumPut
:
    public std::num_put<char>
{
protected:

    iter_type do_put
    (
        iter_type out,
        std::ios_base& str,
        char_type fill,
        double v
    ) const override
    {
        if (Foam::generalFormat(str))
        {
            char buf[128];
            char* end = Foam::writeGeneral
            (
                buf, buf + sizeof(buf), v, int(str.precision())
            );
            if (end != buf)
            {
                return std::copy(buf, end, out);
            }
        }
        return std::num_put<char>::do_put(out, str, fill, v);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::useCharconvNumPut()
{
    static bool installed = false;
    if (!installed)
    {
        std::locale::global(std::locale(std::locale(), new charconvNumPut));
        installed = true;
    }
}


bool Foam::charconvNumPutInUse()
{
    return dynamic_cast<const charconvNumPut*>
    (
        &std::use_facet<std::num_put<char>>(std::locale())
    ) != nullptr;
}


bool Foam::generalFormat(const std::ios_base& str)
{
    const std::ios_base::fmtflags special =
        std::ios_base::floatfield | std::ios_base::showpoint
      | std::ios_base::showpos | std::ios_base::uppercase;
    const std::streamsize precision = str.precision();
    return
        !(str.flags() & special)
     && str.width() == 0
     && precision > 0
     && precision <= 100
     && std::use_facet<std::numpunct<char>>(str.getloc())
           .decimal_point() == '.';
}


char* Foam::writeGeneral(char* first, char* last, double v, int precision)
{
    const std::to_chars_result r = std::to_chars
    (
        first,
        last,
        v,
        std::chars_format::general,
        precision
    );
    return r.ec == std::errc() ? r.ptr : first;
}


char* Foam::writeInteger(char* first, char* last, long v)
{
    const std::to_chars_result r = std::to_chars(first, last, v);
    return r.ec == std::errc() ? r.ptr : first;
}


// ************************************************************************* //
