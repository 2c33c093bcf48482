#include <dec/Connection.h>
#include <dec/NotImplemented.h>

namespace dec {

// Coding 21 (notes §8.4.1). The period matrix P (2g x 2g): entry (i, j) is the integral of the
// harmonic dual 1-form dualBases[j] along generator i, generators()[i]: the sum over the loop's
// steps h of orientationSign(h) * dualBases[j][h.edge().index()] (integrate() in OneForms.h does
// exactly that). Row i is a generator, column j a basis form. Store it in periodMatrix.
void Connection::buildPeriodMatrix()
{
    // TODO(Coding 21)
    throw NotImplemented("Coding 21: Connection::buildPeriodMatrix");
}

}  // namespace dec
