/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) general_2link_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void general_2link_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int general_2link_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int general_2link_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {2, 1, 1};
static const casadi_int casadi_s1[3] = {2, 2, 1};

/* general_2link_mass_matrix:(q[2])->(m[2x2]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=5.1006557747525416e-01;
  a1=3.1694612103077885e-01;
  a2=arg[0]? arg[0][0] : 0;
  a3=cos(a2);
  a4=arg[0]? arg[0][1] : 0;
  a4=(a2+a4);
  a5=cos(a4);
  a3=(a3*a5);
  a5=(a1*a3);
  a0=(a0+a5);
  a2=sin(a2);
  a4=sin(a4);
  a2=(a2*a4);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][0]=a0;
  a0=1.0709650159640177e-01;
  a1=1.5847306051538942e-01;
  a3=(a1*a3);
  a3=(a0+a3);
  a1=(a1*a2);
  a3=(a3+a1);
  if (res[0]!=0) res[0][1]=a3;
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_mass_matrix(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_mass_matrix_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_mass_matrix_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_mass_matrix_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_mass_matrix_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_mass_matrix_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_mass_matrix_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_mass_matrix_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_mass_matrix_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_mass_matrix_name_out(casadi_int i) {
  switch (i) {
    case 0: return "m";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_mass_matrix_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_mass_matrix_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_mass_matrix_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_mass_matrix_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_coriolis_vector:(q[2],qd[2])->(cqd[2]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[1]? arg[1][0] : 0;
  a01=3.1694612103077885e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=arg[0]? arg[0][1] : 0;
  a03=(a02+a03);
  a04=sin(a03);
  a05=cos(a02);
  a06=(a05*a00);
  a06=(a04*a06);
  a02=sin(a02);
  a03=cos(a03);
  a07=arg[1]? arg[1][1] : 0;
  a08=(a00+a07);
  a09=(a03*a08);
  a09=(a02*a09);
  a06=(a06+a09);
  a09=(a01*a06);
  a10=(a02*a00);
  a10=(a03*a10);
  a11=(a04*a08);
  a11=(a05*a11);
  a10=(a10+a11);
  a01=(a01*a10);
  a09=(a09-a01);
  a09=(a00*a09);
  a01=1.5847306051538942e-01;
  a06=(a01*a06);
  a10=(a01*a10);
  a06=(a06-a10);
  a07=(a07*a06);
  a09=(a09+a07);
  a08=(a00*a08);
  a01=(a01*a08);
  a08=(a04*a01);
  a08=(a05*a08);
  a07=(a02*a01);
  a07=(a03*a07);
  a05=(a05*a01);
  a04=(a04*a05);
  a07=(a07-a04);
  a08=(a08+a07);
  a03=(a03*a01);
  a02=(a02*a03);
  a08=(a08-a02);
  a09=(a09-a08);
  if (res[0]!=0) res[0][0]=a09;
  a00=(a00*a06);
  a00=(a00-a07);
  if (res[0]!=0) res[0][1]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_coriolis_vector(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_coriolis_vector_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_coriolis_vector_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_coriolis_vector_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_coriolis_vector_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_coriolis_vector_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_coriolis_vector_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_coriolis_vector_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_coriolis_vector_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_coriolis_vector_name_out(casadi_int i) {
  switch (i) {
    case 0: return "cqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_coriolis_vector_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_coriolis_vector_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_coriolis_vector_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_coriolis_vector_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_gravity:(q[2])->(g[2]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2;
  a0=4.1220191214890765e+00;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[0]? arg[0][1] : 0;
  a2=(a1+a2);
  a2=sin(a2);
  a0=(a0*a2);
  a2=1.1656057520346343e+01;
  a1=sin(a1);
  a2=(a2*a1);
  a2=(a0+a2);
  a2=(-a2);
  if (res[0]!=0) res[0][0]=a2;
  a0=(-a0);
  if (res[0]!=0) res[0][1]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_gravity(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_gravity_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_gravity_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_gravity_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_gravity_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_gravity_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_gravity_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_gravity_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_gravity_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_gravity_name_out(casadi_int i) {
  switch (i) {
    case 0: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_gravity_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_gravity_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_gravity_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_gravity_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_inverse_dynamics:(q[2],qd[2],qdd[2])->(tau[2]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=5.1006557747525416e-01;
  a01=3.1694612103077885e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a04=(a02+a04);
  a05=cos(a04);
  a06=(a03*a05);
  a07=(a01*a06);
  a00=(a00+a07);
  a02=sin(a02);
  a04=sin(a04);
  a07=(a02*a04);
  a08=(a01*a07);
  a00=(a00+a08);
  a08=arg[2]? arg[2][0] : 0;
  a00=(a00*a08);
  a09=1.0709650159640177e-01;
  a10=1.5847306051538942e-01;
  a06=(a10*a06);
  a06=(a09+a06);
  a07=(a10*a07);
  a06=(a06+a07);
  a07=arg[2]? arg[2][1] : 0;
  a11=(a06*a07);
  a00=(a00+a11);
  a11=arg[1]? arg[1][0] : 0;
  a12=(a03*a11);
  a12=(a04*a12);
  a13=arg[1]? arg[1][1] : 0;
  a14=(a11+a13);
  a15=(a05*a14);
  a15=(a02*a15);
  a12=(a12+a15);
  a15=(a01*a12);
  a16=(a02*a11);
  a16=(a05*a16);
  a17=(a04*a14);
  a17=(a03*a17);
  a16=(a16+a17);
  a01=(a01*a16);
  a15=(a15-a01);
  a15=(a11*a15);
  a12=(a10*a12);
  a16=(a10*a16);
  a12=(a12-a16);
  a13=(a13*a12);
  a15=(a15+a13);
  a14=(a11*a14);
  a10=(a10*a14);
  a14=(a04*a10);
  a14=(a03*a14);
  a13=(a02*a10);
  a13=(a05*a13);
  a03=(a03*a10);
  a03=(a04*a03);
  a13=(a13-a03);
  a14=(a14+a13);
  a05=(a05*a10);
  a05=(a02*a05);
  a14=(a14-a05);
  a15=(a15-a14);
  a00=(a00+a15);
  a15=4.1220191214890765e+00;
  a15=(a15*a04);
  a04=1.1656057520346343e+01;
  a04=(a04*a02);
  a04=(a15+a04);
  a00=(a00-a04);
  if (res[0]!=0) res[0][0]=a00;
  a06=(a06*a08);
  a09=(a09*a07);
  a06=(a06+a09);
  a11=(a11*a12);
  a11=(a11-a13);
  a06=(a06+a11);
  a06=(a06-a15);
  if (res[0]!=0) res[0][1]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_inverse_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_inverse_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_inverse_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_inverse_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_inverse_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_inverse_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_inverse_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_inverse_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_inverse_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_inverse_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_inverse_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_inverse_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_inverse_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_inverse_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_forward_dynamics:(q[2],qd[2],tau[2])->(qdd[2]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=3.1694612103077885e-01;
  a03=arg[0]? arg[0][0] : 0;
  a04=arg[0]? arg[0][1] : 0;
  a04=(a03+a04);
  a05=sin(a04);
  a06=cos(a03);
  a07=(a06*a01);
  a07=(a05*a07);
  a03=sin(a03);
  a04=cos(a04);
  a08=arg[1]? arg[1][1] : 0;
  a09=(a01+a08);
  a10=(a04*a09);
  a10=(a03*a10);
  a07=(a07+a10);
  a10=(a02*a07);
  a11=(a03*a01);
  a11=(a04*a11);
  a12=(a05*a09);
  a12=(a06*a12);
  a11=(a11+a12);
  a12=(a02*a11);
  a10=(a10-a12);
  a10=(a01*a10);
  a12=1.5847306051538942e-01;
  a07=(a12*a07);
  a11=(a12*a11);
  a07=(a07-a11);
  a08=(a08*a07);
  a10=(a10+a08);
  a09=(a01*a09);
  a09=(a12*a09);
  a08=(a05*a09);
  a08=(a06*a08);
  a11=(a03*a09);
  a11=(a04*a11);
  a13=(a06*a09);
  a13=(a05*a13);
  a11=(a11-a13);
  a08=(a08+a11);
  a09=(a04*a09);
  a09=(a03*a09);
  a08=(a08-a09);
  a10=(a10-a08);
  a00=(a00-a10);
  a10=4.1220191214890765e+00;
  a10=(a10*a05);
  a08=1.1656057520346343e+01;
  a08=(a08*a03);
  a08=(a10+a08);
  a00=(a00+a08);
  a08=5.1006557747525416e-01;
  a06=(a06*a04);
  a04=(a02*a06);
  a08=(a08+a04);
  a03=(a03*a05);
  a02=(a02*a03);
  a08=(a08+a02);
  a02=(a00/a08);
  a05=1.0709650159640177e-01;
  a06=(a12*a06);
  a06=(a05+a06);
  a12=(a12*a03);
  a06=(a06+a12);
  a06=(a06/a08);
  a12=arg[2]? arg[2][1] : 0;
  a01=(a01*a07);
  a01=(a01-a11);
  a12=(a12-a01);
  a12=(a12+a10);
  a00=(a06*a00);
  a12=(a12-a00);
  a00=casadi_sq(a06);
  a00=(a00*a08);
  a05=(a05-a00);
  a12=(a12/a05);
  a06=(a06*a12);
  a02=(a02-a06);
  if (res[0]!=0) res[0][0]=a02;
  if (res[0]!=0) res[0][1]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_forward_dynamics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_forward_dynamics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_forward_dynamics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_forward_dynamics_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_forward_dynamics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_forward_dynamics_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_forward_dynamics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_forward_dynamics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_forward_dynamics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_forward_dynamics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "qdd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_forward_dynamics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_forward_dynamics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_forward_dynamics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_forward_dynamics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_computed_torque:(q[2],qd[2],q_ref[2],qd_ref[2],qdd_ref[2])->(tau[2]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=5.1006557747525416e-01;
  a01=3.1694612103077885e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=cos(a05);
  a07=(a03*a06);
  a08=(a01*a07);
  a00=(a00+a08);
  a08=sin(a02);
  a05=sin(a05);
  a09=(a08*a05);
  a10=(a01*a09);
  a00=(a00+a10);
  a10=arg[4]? arg[4][0] : 0;
  a11=20.;
  a12=arg[3]? arg[3][0] : 0;
  a13=arg[1]? arg[1][0] : 0;
  a12=(a12-a13);
  a12=(a11*a12);
  a10=(a10+a12);
  a12=100.;
  a14=arg[2]? arg[2][0] : 0;
  a14=(a14-a02);
  a14=(a12*a14);
  a10=(a10+a14);
  a00=(a00*a10);
  a14=1.0709650159640177e-01;
  a02=1.5847306051538942e-01;
  a07=(a02*a07);
  a07=(a14+a07);
  a09=(a02*a09);
  a07=(a07+a09);
  a09=arg[4]? arg[4][1] : 0;
  a15=arg[3]? arg[3][1] : 0;
  a16=arg[1]? arg[1][1] : 0;
  a15=(a15-a16);
  a11=(a11*a15);
  a09=(a09+a11);
  a11=arg[2]? arg[2][1] : 0;
  a11=(a11-a04);
  a12=(a12*a11);
  a09=(a09+a12);
  a12=(a07*a09);
  a00=(a00+a12);
  a12=(a03*a13);
  a12=(a05*a12);
  a11=(a13+a16);
  a04=(a06*a11);
  a04=(a08*a04);
  a12=(a12+a04);
  a04=(a01*a12);
  a15=(a08*a13);
  a15=(a06*a15);
  a17=(a05*a11);
  a17=(a03*a17);
  a15=(a15+a17);
  a01=(a01*a15);
  a04=(a04-a01);
  a04=(a13*a04);
  a12=(a02*a12);
  a15=(a02*a15);
  a12=(a12-a15);
  a16=(a16*a12);
  a04=(a04+a16);
  a11=(a13*a11);
  a02=(a02*a11);
  a11=(a05*a02);
  a11=(a03*a11);
  a16=(a08*a02);
  a16=(a06*a16);
  a03=(a03*a02);
  a03=(a05*a03);
  a16=(a16-a03);
  a11=(a11+a16);
  a06=(a06*a02);
  a06=(a08*a06);
  a11=(a11-a06);
  a04=(a04-a11);
  a00=(a00+a04);
  a04=4.1220191214890765e+00;
  a04=(a04*a05);
  a05=1.1656057520346343e+01;
  a05=(a05*a08);
  a05=(a04+a05);
  a00=(a00-a05);
  if (res[0]!=0) res[0][0]=a00;
  a07=(a07*a10);
  a14=(a14*a09);
  a07=(a07+a14);
  a13=(a13*a12);
  a13=(a13-a16);
  a07=(a07+a13);
  a07=(a07-a04);
  if (res[0]!=0) res[0][1]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_computed_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_computed_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_computed_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_computed_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_computed_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_computed_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_computed_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_computed_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_computed_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_computed_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_computed_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_computed_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_computed_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_computed_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* general_2link_hinf_torque:(q[2],qd[2],q_ref[2],qd_ref[2],qdd_ref[2])->(tau[2]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=5.1006557747525416e-01;
  a01=3.1694612103077885e-01;
  a02=arg[0]? arg[0][0] : 0;
  a03=cos(a02);
  a04=arg[0]? arg[0][1] : 0;
  a05=(a02+a04);
  a06=cos(a05);
  a07=(a03*a06);
  a08=(a01*a07);
  a00=(a00+a08);
  a08=sin(a02);
  a05=sin(a05);
  a09=(a08*a05);
  a10=(a01*a09);
  a00=(a00+a10);
  a10=arg[4]? arg[4][0] : 0;
  a11=20.;
  a12=arg[3]? arg[3][0] : 0;
  a13=arg[1]? arg[1][0] : 0;
  a12=(a12-a13);
  a14=(a11*a12);
  a10=(a10+a14);
  a14=100.;
  a15=arg[2]? arg[2][0] : 0;
  a15=(a15-a02);
  a02=(a14*a15);
  a10=(a10+a02);
  a02=(a00*a10);
  a16=1.0709650159640177e-01;
  a17=1.5847306051538942e-01;
  a07=(a17*a07);
  a07=(a16+a07);
  a09=(a17*a09);
  a07=(a07+a09);
  a09=arg[4]? arg[4][1] : 0;
  a18=arg[3]? arg[3][1] : 0;
  a19=arg[1]? arg[1][1] : 0;
  a18=(a18-a19);
  a11=(a11*a18);
  a09=(a09+a11);
  a11=arg[2]? arg[2][1] : 0;
  a11=(a11-a04);
  a14=(a14*a11);
  a09=(a09+a14);
  a14=(a07*a09);
  a02=(a02+a14);
  a14=(a03*a13);
  a14=(a05*a14);
  a04=(a13+a19);
  a20=(a06*a04);
  a20=(a08*a20);
  a14=(a14+a20);
  a20=(a01*a14);
  a21=(a08*a13);
  a21=(a06*a21);
  a22=(a05*a04);
  a22=(a03*a22);
  a21=(a21+a22);
  a01=(a01*a21);
  a20=(a20-a01);
  a20=(a13*a20);
  a14=(a17*a14);
  a21=(a17*a21);
  a14=(a14-a21);
  a19=(a19*a14);
  a20=(a20+a19);
  a04=(a13*a04);
  a17=(a17*a04);
  a04=(a05*a17);
  a04=(a03*a04);
  a19=(a08*a17);
  a19=(a06*a19);
  a03=(a03*a17);
  a03=(a05*a03);
  a19=(a19-a03);
  a04=(a04+a19);
  a06=(a06*a17);
  a06=(a08*a06);
  a04=(a04-a06);
  a20=(a20-a04);
  a02=(a02+a20);
  a20=4.1220191214890765e+00;
  a20=(a20*a05);
  a05=1.1656057520346343e+01;
  a05=(a05*a08);
  a05=(a20+a05);
  a02=(a02-a05);
  a05=5.0000000000000289e-01;
  a15=(a05*a15);
  a08=2.5249999999999999e+00;
  a12=(a08*a12);
  a15=(a15+a12);
  a12=(a15/a00);
  a04=(a07/a00);
  a05=(a05*a11);
  a08=(a08*a18);
  a05=(a05+a08);
  a15=(a04*a15);
  a05=(a05-a15);
  a15=casadi_sq(a04);
  a15=(a15*a00);
  a15=(a16-a15);
  a05=(a05/a15);
  a04=(a04*a05);
  a12=(a12-a04);
  a02=(a02+a12);
  if (res[0]!=0) res[0][0]=a02;
  a07=(a07*a10);
  a16=(a16*a09);
  a07=(a07+a16);
  a13=(a13*a14);
  a13=(a13-a19);
  a07=(a07+a13);
  a07=(a07-a20);
  a07=(a07+a05);
  if (res[0]!=0) res[0][1]=a07;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_hinf_torque(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int general_2link_hinf_torque_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void general_2link_hinf_torque_release(int mem) {
}

CASADI_SYMBOL_EXPORT void general_2link_hinf_torque_incref(void) {
}

CASADI_SYMBOL_EXPORT void general_2link_hinf_torque_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int general_2link_hinf_torque_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int general_2link_hinf_torque_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real general_2link_hinf_torque_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_hinf_torque_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    case 2: return "q_ref";
    case 3: return "qd_ref";
    case 4: return "qdd_ref";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* general_2link_hinf_torque_name_out(casadi_int i) {
  switch (i) {
    case 0: return "tau";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_hinf_torque_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* general_2link_hinf_torque_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int general_2link_hinf_torque_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int general_2link_hinf_torque_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


