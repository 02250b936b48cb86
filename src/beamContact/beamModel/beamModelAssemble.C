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
    The assembly of the beams and contacts, at the state where the time
    integrator evaluates the forces of the step, and the evaluation of the
    beams at the converged state at the step end.

\*---------------------------------------------------------------------------*/

#include "beamModel.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::beamModel::evaluateStepEnd(const scalar t)
{
    // The end-face resultants of the evaluation state (the reactions that
    // act over the step), then the end nodes and faces of the state at t
    // itself, for the stored state (strains, end rotations) and the output
    // (energies, beamEnds.dat). The contacts keep the kernels of the
    // evaluation state: contacts.dat, their energy and their stored state
    // (the friction's stick points) are those of the forces that acted
    // over the step (at the step end a penalty contact that opened within
    // the step would show a tensile force). Nothing is assembled: the
    // evaluation of the end nodes and faces is all the stored state and
    // the output read
    const scalar s = integrator_->evaluationFraction(t);
    evaluatedEnds_.setSize(beams_.size());
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        const beamFace& f0 = b.faces()[0];
        const beamFace& f1 = b.faces()[b.nCells()];
        evaluatedEnds_[bi] = FixedList<vector, 4>({f0.n, f0.m, f1.n, f1.m});
    }
    forAll(beams_, bi)
    {
        beam& b = beams_[bi];
        b.viscous().setFactor(s*integrator_->strainRateFactor(bi, t));
        b.evaluate(t, t, true);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::beamModel::assemble
(
    beamSystem& system,
    const scalar t,
    const bool jac,
    const scalar tPrescribed,
    const label iteration
)
{
    // (residuals only: the blocks keep the tangent of the last Newton
    // iteration, which the nested multiplier update reads)
    if (jac)
    {
        system.reset();
    }
    else
    {
        system.resetResiduals();
    }
    const scalar te = integrator_->evaluationTime(t);
    const scalar tpe = tPrescribed == t ? te : tPrescribed;
    integrator_->toEvaluationState(beams_, t);

    // A parallel run: the rows of the system's partition (those of this
    // rank's beams if it has none)
    beams_.setRowRanks(system.rowRanks(), system.partitionVersion());
    forAll(beams_, bi)
    {
        beam& b = beams_[bi];
        b.viscous().setFactor(integrator_->strainRateFactor(bi, t));
        if (beams_.assemblesAll(bi))
        {
            b.assemble(te, system, jac, tpe);
        }
        else if (beams_.assembles(bi))
        {
            b.assemble(te, system, jac, tpe, beams_.ownRows());
        }
        else
        {
            // Another rank's beam (parallel run): the end nodes of its
            // curve, and its faces where they may be written (the
            // evaluations of residuals only: converged states)
            b.evaluate(te, tpe, !jac);
        }
    }
    for (contactKind& k : contact_)
    {
        k.setEvaluationFraction(integrator_->evaluationFraction(t));
        k.evaluate(te);
        if (iteration == 2 || (iteration > 2 && k.everyIteration()))
        {
            k.updateActiveSet(false);
        }
        k.updateMultipliersInside(iteration);
        k.addTo(system, jac);
    }
    integrator_->fromEvaluationState(beams_, system, jac, t);
    integrator_->addTo(system, t, jac);

    // The scale of the relative residual test and the end rotations'
    // convergence, of this rank's beams, go with its residuals: one
    // message to every other rank
    scalar Lmax = 0;
    for (const beam& b : beams_)
    {
        Lmax = max(Lmax, b.length());
    }
    // (of the faces of its rows: those it evaluated)
    List<scalar> maxima(2, Zero);
    forAll(beams_, bi)
    {
        const beam& b = beams_[bi];
        if (!beams_.assembles(bi))
        {
            continue;
        }
        const bool all = beams_.assemblesAll(bi);
        forAll(b.faces(), fi)
        {
            const beamFace& f = b.faces()[fi];
            if (all || b.ownsFace(fi, beams_.ownRows()))
            {
                maxima[0] = max(maxima[0], max(mag(f.n), mag(f.m)/Lmax));
            }
        }
        maxima[1] = max(maxima[1], b.endsConverged() ? 0 : 1);
    }
    timer_.timeIncrement();
    if (beams_.rowsOfBeams())
    {
        system.sumResiduals(beams_.offset(), beams_.nLocalCells(), maxima);
    }
    else
    {
        // (rows of no contiguous range: each sent with its cell)
        system.sumResiduals(0, 0, maxima);
    }
    communicationTime_ += timer_.timeIncrement();
    largestResultant_ = maxima[0];
    endsConverged_ = maxima[1] == 0;
}


void Foam::beamModel::evaluate(const scalar t)
{
    beamSystem system(beams_.nCells());
    assemble(system, t, false);
}


// ************************************************************************* //
