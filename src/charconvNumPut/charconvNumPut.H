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

Description
    Faster writing of floating-point numbers, the same characters.

    OpenFOAM writes a scalar with the stream's precision in the general
    format (std::ostream << double, i.e. printf "%.*g"), which glibc does
    with multi-precision arithmetic: about half a microsecond a number,
    most of the writing time of a run (fields, points, restart state,
    postProcessing tables). useCharconvNumPut() puts into the global
    locale a std::num_put facet that writes such numbers with std::to_chars
    (C++17, the Ryu algorithm of libstdc++), which the standard defines to
    give the characters of printf: about four times faster. Any other
    number format (fixed, scientific, showpoint, showpos, uppercase, a
    field width, a decimal point other than '.') is left to the standard
    facet. Streams opened afterwards use it.

    writeGeneral and writeInteger give the same characters into a buffer,
    for tables written row by row (contacts.dat) and lists written in one
    piece (asciiIOField.H) without a stream call per number; generalFormat
    tells whether a stream writes that format. This library is compiled as C++17 and includes no OpenFOAM
    header (v1912 is C++11); its interface is these five functions.

SourceFiles
    charconvNumPut.C

\*---------------------------------------------------------------------------*/

#ifndef charconvNumPut_H
#define charconvNumPut_H

#include <ios>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Put the to_chars num_put facet into the global locale (once; later
//- calls do nothing)
void useCharconvNumPut();

//- Does the global locale write numbers with it?
bool charconvNumPutInUse();

//- Does str write doubles in the general format that writeGeneral gives
//- (no floatfield, showpoint, showpos or uppercase flag, no field width,
//- a precision in 1 ... 100, the decimal point '.')?
bool generalFormat(const std::ios_base& str);

//- Write v into [first, last) as that facet does (general format, the
//- given significant digits); the end of the characters, or first if they
//- do not fit
char* writeGeneral(char* first, char* last, double v, int precision);

//- Write the integer v into [first, last); the end, or first if it does
//- not fit
char* writeInteger(char* first, char* last, long v);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
