#pragma once
#include <omp.h>
#include <cstdio>
struct DiagT { double t[8] = {}; const char* name; explicit DiagT(const char* n):name(n){} ~DiagT(){ fprintf(stderr,"DIAGT %-8s t0 %.3f t1 %.3f\n",name,t[0],t[1]);} };
struct DiagScope { DiagT& d; int t; double a; DiagScope(DiagT& dd):d(dd),t(omp_get_thread_num()),a(omp_get_wtime()){} ~DiagScope(){ d.t[t]+=omp_get_wtime()-a; } };
#define DIAG_SCOPE(name) static DiagT dg_(name); DiagScope ds_(dg_);
