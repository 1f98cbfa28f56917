#include "conformingMesh.H"
