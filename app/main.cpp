#include "app/application.h"

int main(int argc, char **argv)
{
    return starbench::app::runApplication(argc, argv);
}
