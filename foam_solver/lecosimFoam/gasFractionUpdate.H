// The particles define the gas fraction and the momentum exchange of this step.
// Without particles the gas fraction stays 1 and the exchange 0 (the column is empty).
gasFractionf = fvc::interpolate(gasFraction);
alphaPhi = gasFractionf*phi;
