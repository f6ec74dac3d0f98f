// core/gsl_handle.hpp -- GSL objects (workspaces, solvers, random generators, vectors) owned
// RAII, freed with their own GSL function however the scope is left; GSL errors as statuses.
#pragma once
#include <gsl/gsl_errno.h>

#include <memory>
#include <new>

namespace adem {

template <class T>
using GslHandle = std::unique_ptr<T, void (*)(T*)>;

// Takes ownership of what a gsl_*_alloc returned; std::bad_alloc when it returned null.
template <class T>
GslHandle<T> gsl_owned(T* allocated, void (*free)(T*))
{
    if (!allocated) throw std::bad_alloc();
    return GslHandle<T>(allocated, free);
}

// GSL's default error handler aborts the program; within the scope of one of these a GSL
// failure is a status the caller looks at instead.
class GslErrorsAsStatus {
public:
    GslErrorsAsStatus() : old_(gsl_set_error_handler_off()) {}
    ~GslErrorsAsStatus() { gsl_set_error_handler(old_); }
    GslErrorsAsStatus(const GslErrorsAsStatus&) = delete;
    GslErrorsAsStatus& operator=(const GslErrorsAsStatus&) = delete;

private:
    gsl_error_handler_t* old_;
};

}  // namespace adem
