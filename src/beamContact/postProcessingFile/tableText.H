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

Class
    Foam::tableText

Description
    Rows of a postProcessing table built in a buffer, each number as a
    stream writes it at 12 digits (charconvNumPut.H), and handed to the file
    in one call: one stream call per row or step instead of one per number
    (a row of beamEnds.dat holds 12 numbers per beam, contacts.dat a row per
    contact).

\*---------------------------------------------------------------------------*/

#ifndef tableText_H
#define tableText_H

#include "OFstream.H"
#include "vector.H"
#include "charconvNumPut.H"
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class tableText Declaration
\*---------------------------------------------------------------------------*/

class tableText
{
protected:

    // Protected Data

        //- The text so far
        std::string s_;


public:

    // Member Functions

        tableText& operator<<(const double v)
        {
            char buf[64];
            char* end = writeGeneral(buf, buf + sizeof(buf), v, 12);
            s_.append(buf, end);
            return *this;
        }

        tableText& operator<<(const label v)
        {
            char buf[32];
            char* end = writeInteger(buf, buf + sizeof(buf), v);
            s_.append(buf, end);
            return *this;
        }

        tableText& operator<<(const std::string& text)
        {
            s_ += text;
            return *this;
        }

        tableText& operator<<(const char c)
        {
            s_ += c;
            return *this;
        }

        //- The three components of v, each after a space
        tableText& operator<<(const vector& v)
        {
            return *this << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
        }

        //- Write the text so far to os (flushed: a run killed later keeps
        //- the rows) and start again
        void writeTo(OFstream& os)
        {
            os.stdStream().write(s_.data(), s_.size());
            os.flush();
            s_.clear();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
