forAll(superficialInlets, i)
{
    const label patchi = superficialInlets[i];
    const scalarField& epsInlet = gasFraction.boundaryField()[patchi];
    U.boundaryFieldRef()[patchi] == superficialVelocity*(1.0/epsInlet);
}
