// SPDX-License-Identifier: BSD-3-Clause
// Pointer move -> first changed pixel of a window region under X (Testing/Benchmarks/RESULTS.md,
// "measured, not asserted"): XWarpPointer, then XGetImage of the region until a pixel differs.
//   cc -O2 -o x-hover-latency Utilities/x-hover-latency.c -lX11
//   x-hover-latency WINDOW_ID MOVES X Y WIDTH HEIGHT
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
static double now(void){struct timespec t;clock_gettime(CLOCK_MONOTONIC,&t);return t.tv_sec*1e3+t.tv_nsec/1e6;}
static int cmp(const void*a,const void*b){double x=*(double*)a,y=*(double*)b;return x<y?-1:x>y;}
int main(int argc,char**argv){
  Display*d=XOpenDisplay(0); Window w=strtoul(argv[1],0,0); int n=atoi(argv[2]);
  int rx=atoi(argv[3]),ry=atoi(argv[4]),rw=atoi(argv[5]),rh=atoi(argv[6]);
  int pts[][2]={{300,184},{176,250},{420,170},{200,380},{300,66},{100,300}};
  int np=sizeof(pts)/sizeof(pts[0]); double*ms=malloc(sizeof(double)*n); int got=0;
  for(int i=0;i<n;i++){
    usleep(150000);
    XImage*ref=XGetImage(d,w,rx,ry,rw,rh,AllPlanes,ZPixmap);
    int*p=pts[i%np];
    double t0=now();
    XWarpPointer(d,None,w,0,0,0,0,p[0],p[1]); XFlush(d);
    double t1=-1;
    while(now()-t0<1000){
      XImage*im=XGetImage(d,w,rx,ry,rw,rh,AllPlanes,ZPixmap);
      int diff=memcmp(im->data,ref->data,im->bytes_per_line*rh)!=0;
      XDestroyImage(im);
      if(diff){t1=now();break;}
    }
    XDestroyImage(ref);
    if(t1>0) ms[got++]=t1-t0;
  }
  qsort(ms,got,sizeof(double),cmp);
  printf("moves %d changed %d median %.1f ms (min %.1f, max %.1f)\n",n,got,got?ms[got/2]:-1,got?ms[0]:-1,got?ms[got-1]:-1);
  return 0;
}
