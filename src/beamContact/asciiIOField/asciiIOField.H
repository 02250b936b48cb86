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
    Foam::asciiIOField

Description
    An IOField of vector-space values (vector, tensor, ...) whose ASCII
    list is written in one piece: the characters of UList::writeList
    (size, one value per line) with the numbers of writeGeneral (those of
    the stream: charconvNumPut.H), built in a buffer and handed to the
    file at once instead of a stream call per number and bracket, which
    is most of the time of writing the deformed mesh points. Short or
    uniform lists, binary streams and number formats other than the
    general one are left to IOField.

    writeList is also the writer of such lists in other files (the
    restart state).

SourceFiles
    asciiIOField.H

\*---------------------------------------------------------------------------*/

#ifndef asciiIOField_H
#define asciiIOField_H

#include "IOField.H"
#include "OSstream.H"
#include "charconvNumPut.H"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class asciiIOField Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class asciiIOField
:
    public IOField<Type>
{
public:

    // Constructors

        //- Construct from IOobject and a copy of the values
        asciiIOField(const IOobject& io, const UList<Type>& values)
        :
            IOField<Type>(io, values)
        {}


    // Static Member Functions

        //- Write list to os as UList::writeList does in ASCII (a list
        //- longer than 10, not uniform); false, with nothing written, where
        //- that does not apply
        static bool writeList(Ostream& os, const UList<Type>& list)
        {
            OSstream* file = dynamic_cast<OSstream*>(&os);
            const label len = list.size();
            if
            (
                !file || os.format() != IOstream::ASCII || len <= 10
             || list.uniform()
            )
            {
                return false;
            }
            std::ostream& out = file->stdStream();
            if (!generalFormat(out))
            {
                return false;
            }
            const int precision = int(out.precision());

            const direction nCmpts = pTraits<Type>::nComponents;
            std::string text;
            text.reserve(16 + len*nCmpts*(precision + 8));
            char number[128];
            text += '\n';
            const char* sizeEnd =
                writeInteger(number, number + sizeof(number), len);
            text.append(number, std::size_t(sizeEnd - number));
            text += "\n(\n";
            for (const Type& v : list)
            {
                text += '(';
                for (direction c = 0; c < nCmpts; ++c)
                {
                    if (c)
                    {
                        text += ' ';
                    }
                    const char* end = writeGeneral
                    (
                        number,
                        number + sizeof(number),
                        component(v, c),
                        precision
                    );
                    if (end == number)
                    {
                        return false;
                    }
                    text.append(number, std::size_t(end - number));
                }
                text += ")\n";
            }
            text += ")\n";
            out.write(text.data(), std::streamsize(text.size()));
            return true;
        }


    // Member Functions

        //- Write the values (writeList, else as IOField)
        virtual bool writeData(Ostream& os) const
        {
            if (writeList(os, *this))
            {
                return os.good();
            }
            return IOField<Type>::writeData(os);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
